#!/usr/bin/env bash
# expect.sh CODE PATTERN CMD...: runs CMD, passes when it exits with CODE and its
# combined output matches the extended regular expression PATTERN.
# Standard input is passed through, so piped REPL tests work.
code=$1 pattern=$2
shift 2
out=$("$@" 2>&1)
got=$?
if [ "$got" -ne "$code" ]; then
  printf 'expected exit code %s, got %s; output:\n%s\n' "$code" "$got" "$out"
  exit 1
fi
if ! printf '%s\n' "$out" | grep -Eq -- "$pattern"; then
  printf 'output does not match /%s/:\n%s\n' "$pattern" "$out"
  exit 1
fi
