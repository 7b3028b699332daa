#!/usr/bin/env bash
# no_partial_output.sh VHUMAN DIR STORY: a bad story exits 2 and writes nothing.
set -u
vhuman=$1 dir=$2 story=$3
rm -rf "$dir"
"$vhuman" run "$story" --out "$dir/out" >/dev/null 2>&1
code=$?
[ "$code" -eq 2 ] || { echo "expected exit 2, got $code"; exit 1; }
[ ! -e "$dir/out" ] || { echo "output left behind:"; ls -R "$dir/out"; exit 1; }
echo "exit 2, nothing written"
