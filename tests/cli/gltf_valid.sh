#!/usr/bin/env bash
# gltf_valid.sh VHUMAN DIR STORY NODE_MODULES: runs the story and checks
# OUT/scene.glb with the Khronos glTF validator (zero errors).
set -eu
vhuman=$1 dir=$2 story=$3 modules=$4
rm -rf "$dir"
"$vhuman" run "$story" --out "$dir" >/dev/null
command -v node >/dev/null || { echo "node is not installed (scripts/setup.sh installs it)"; exit 1; }
node "$(dirname "$0")/validate_gltf.mjs" "$modules" "$dir/scene.glb"
