#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (AddressSanitizer + UBSan, coverage in
# every vhuman library) in their own build folder and fuzzes each one for a
# bounded time. Fails on a crash, a sanitizer report, a leak, an input that
# takes over 1 s or over 2 GB. A failing input is left in
# BUILD/artifacts/<target>/; copy it into tests/fuzz/regressions/<target>/ so
# the normal test suite (fuzz.<target>) replays it from then on.
#   VH_FUZZ_BUILD    build folder (default: build-fuzz at the top of the tree)
#   VH_FUZZ_SECONDS  seconds per target (default: 48: five targets in the
#                    four minutes CI gave four targets of 60 s)
#   VH_FUZZ_TARGETS  targets to run (default: "parser story scene bvh sim")
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${VH_FUZZ_BUILD:-$root/build-fuzz}"
seconds="${VH_FUZZ_SECONDS:-48}"
targets="${VH_FUZZ_TARGETS:-parser story scene bvh sim}"

# clang and its libFuzzer runtime come from Debian's packages.
missing=""
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "fuzz: installing Debian packages:$missing"
  $sudo apt-get update -qq
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends $missing >/dev/null
fi

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DASAN=ON -DVH_FUZZ=ON -DVH_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link >/dev/null
fuzzers=()
for t in $targets; do fuzzers+=("fuzz_$t"); done
cmake --build "$build" -j"$(nproc)" --target "${fuzzers[@]}"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:symbolize=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=()
for t in $targets; do
  work="$build/fuzz-corpus/$t"
  artifacts="$build/artifacts/$t"
  mkdir -p "$work" "$artifacts"
  echo "fuzz: $t for ${seconds}s"
  # New inputs go into the first folder (the build's working corpus); the seed
  # corpus in the source tree is only read.
  if ! "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$artifacts/" \
      "$work" "$root/tests/fuzz/corpus/$t" >"$build/fuzz-$t.log" 2>&1; then
    failed+=("$t")
    tail -n 60 "$build/fuzz-$t.log"
    echo "fuzz: $t FAILED; input(s) in $artifacts/, log in $build/fuzz-$t.log"
  else
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$build/fuzz-$t.log" | sed "s/^/fuzz: $t /"
  fi
done
if [ "${#failed[@]}" -gt 0 ]; then
  echo "fuzz: failed: ${failed[*]}"
  exit 1
fi
echo "fuzz: all targets clean"
