#!/usr/bin/env bash
# readonly_out.sh VHUMAN DIR: a --out folder that cannot be written (immutable
# for root, mode 555 otherwise) is refused with exit 2 before the story runs,
# and the previous run's outputs in it stay as they were. Skips (77) where the
# file system cannot make the folder unwritable.
set -u
vhuman=$1 dir=$2
rm -rf "$dir"
mkdir -p "$dir/out"
echo previous > "$dir/out/trace.json"
if [ "$(id -u)" -eq 0 ]; then
  chattr +i "$dir/out" 2>/dev/null || { echo "chattr +i is not supported here"; exit 77; }
  undo() { chattr -i "$dir/out"; }
else
  chmod 555 "$dir/out"
  undo() { chmod 755 "$dir/out"; }
fi
# stdout is kept: a story that ran would have narrated something.
out=$("$vhuman" run --out "$dir/out" 2>"$dir.err")
code=$?
msg=$(cat "$dir.err")
rm -f "$dir.err"
undo
[ -z "$out" ] || { echo "the story ran before the refusal: $out"; exit 1; }
[ "$code" -eq 2 ] || { echo "expected exit 2, got $code: $msg"; exit 1; }
case "$msg" in *"cannot be replaced"*) ;; *) echo "unexpected message: $msg"; exit 1 ;; esac
[ "$(cat "$dir/out/trace.json")" = previous ] || { echo "the previous trace.json changed"; exit 1; }
[ -z "$(ls -A "$dir" | grep -v '^out$')" ] || { echo "left behind:"; ls -A "$dir"; exit 1; }
echo "refused: $msg"
