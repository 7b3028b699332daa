#!/usr/bin/env bash
# no_oiio_linked.sh VHUMAN PLUGIN: vhuman neither names OpenImageIO among its
# NEEDED entries nor loads it through another library at start-up (it costs
# ~270 shared libraries); the PNG writer plugin is what links it.
set -u
vhuman=$1 plugin=$2
needed=$(readelf -d "$vhuman" | grep NEEDED) || { echo "readelf -d $vhuman failed"; exit 1; }
if grep -qi openimageio <<<"$needed"; then
  echo "vhuman links OpenImageIO:"; grep -i openimageio <<<"$needed"; exit 1
fi
if ldd "$vhuman" | grep -qi openimageio; then
  echo "vhuman loads OpenImageIO at start-up through:"; ldd "$vhuman" | grep -i openimageio; exit 1
fi
# Not vacuous: the plugin is where OpenImageIO went.
readelf -d "$plugin" | grep NEEDED | grep -qi openimageio || { echo "$plugin does not link OpenImageIO"; exit 1; }
echo "vhuman: $(grep -c . <<<"$needed") NEEDED, none OpenImageIO; $(ldd "$vhuman" | grep -c '=>') libraries in all"
