#!/usr/bin/env bash
# Installs the Debian 12 packages vhuman needs (only those missing; silent and
# fast when all are there), then configures and builds in Release into build/.
# Runs as root, or through sudo otherwise. Sourced by scripts/demo and scripts/test.
set -euo pipefail

VH_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VH_BUILD="${VH_BUILD:-$VH_ROOT/build}"

VH_PACKAGES=(
  g++ cmake make pkg-config
  libglm-dev nlohmann-json3-dev libreadline-dev
  libembree-dev libtbb-dev libopenimageio-dev librecast-dev
  wordnet-base wordnet-dev libtinygltf-dev libtinyobjloader-dev libcli11-dev
  libgtest-dev libbenchmark-dev libcpp-httplib-dev libpugixml-dev libespeak-ng-dev
  assimp-utils
  chromium
)

vh_missing_packages() {
  local p
  for p in "${VH_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}

vh_install_packages() {
  local missing
  missing=$(vh_missing_packages)
  [ -z "$missing" ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "vhuman: installing Debian packages:" $missing
  $sudo apt-get update -qq
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends $missing >/dev/null
}

# Extra CMake options come from VH_CMAKE_ARGS (e.g. "-DASAN=ON"), not from
# arguments, since the scripts that source this file take their own.
vh_build() {
  # shellcheck disable=SC2086
  cmake -S "$VH_ROOT" -B "$VH_BUILD" -DCMAKE_BUILD_TYPE=Release -DWERROR=ON ${VH_CMAKE_ARGS:-} >/dev/null
  cmake --build "$VH_BUILD" -j"$(nproc)"
}

# npm packages installed into the build folder, only when missing: the Khronos
# glTF validator (a CTest test runs it on scene.glb), three.js (the live view's
# page, which `vhuman serve` serves from there) and playwright-core (drives
# Debian's chromium in the browser test). Pinned, so every build serves and
# tests the same code.
VH_NPM_PACKAGES=(
  "gltf-validator@2.0.0-dev.3.10"
  "three@0.187.0"
  "playwright-core@1.66.0"
)
vh_install_npm() {
  local dir="$VH_BUILD/npm" spec name version missing=()
  for spec in "${VH_NPM_PACKAGES[@]}"; do
    name="${spec%@*}"
    version="${spec##*@}"
    grep -qs "\"version\": \"$version\"" "$dir/node_modules/$name/package.json" || missing+=("$spec")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if ! command -v npm >/dev/null; then
    # Debian's Node.js and npm, unless a Node.js with its own npm is there.
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    echo "vhuman: installing Debian packages: nodejs npm"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
  fi
  mkdir -p "$dir"
  echo "vhuman: installing npm ${missing[*]} into $dir"
  npm install --prefix "$dir" --no-audit --no-fund --silent "${missing[@]}" >/dev/null
}

vh_install_packages
vh_install_npm
vh_build
