#!/usr/bin/env bash
# deterministic.sh VHUMAN DIR: runs the demo twice with the same seed and
# requires byte-identical outputs.
set -eu
vhuman=$1 dir=$2
rm -rf "$dir"
"$vhuman" run --out "$dir/a" >/dev/null
"$vhuman" run --out "$dir/b" >/dev/null
for f in "$dir"/a/*; do
  cmp "$f" "$dir/b/$(basename "$f")"
done
echo "identical: $(ls "$dir/a" | tr '\n' ' ')"
