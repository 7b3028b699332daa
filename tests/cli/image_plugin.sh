#!/usr/bin/env bash
# image_plugin.sh VHUMAN PLUGIN DIR STORY: a copy of vhuman in DIR/bin with the
# PNG writer plugin beside it loads that copy of the plugin (found through the
# executable's folder, ahead of the build's path), and writes frames and a
# contact sheet as PNGs, with no temporary file left behind.
set -u
vhuman=$1 plugin=$2 dir=$3 story=$4
rm -rf "$dir"
mkdir -p "$dir/bin"
cp "$vhuman" "$plugin" "$dir/bin/" || exit 1
name=$(basename "$plugin")
# glibc's loader logs every file it maps, dlopen's included; "generating link
# map" is logged only for a file it opened (not for each one it tries).
LD_DEBUG=files LD_DEBUG_OUTPUT="$dir/ld" "$dir/bin/vhuman" run "$story" --out "$dir/out" --frames 60 --sheet 60 \
  >"$dir/run.txt" 2>&1 || { echo "vhuman run failed:"; cat "$dir/run.txt"; exit 1; }
loaded=$(grep -h "file=.*/$name \[0\]; *generating link map" "$dir"/ld.*)
grep -q "file=$dir/bin/$name " <<<"$loaded" || { echo "$dir/bin/$name was not the plugin loaded: $loaded"; exit 1; }
shopt -s nullglob
frames=("$dir"/out/frames/frame_*.png)
[ ${#frames[@]} -gt 0 ] || { echo "no frames written"; exit 1; }
for f in "${frames[@]}" "$dir/out/sheet.png"; do
  [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || { echo "$f is not a PNG"; exit 1; }
done
leftover=("$dir"/out/*.tmp* "$dir"/out/frames/*.tmp*)
[ ${#leftover[@]} -eq 0 ] || { echo "temporary files left: ${leftover[*]}"; exit 1; }
echo "plugin from $dir/bin; ${#frames[@]} frames and a sheet written"
