#!/usr/bin/env bash
# `make fuzz` (60 s) and part of `make test` (20 s): builds the libFuzzer target for the
# scenario, --set, sweep-file and tuned-gains parsers with clang (ASan + UBSan, toml++
# compiled in and instrumented) into BUILD and runs it from the seed corpus: the shipped
# scenarios, sweeps/ and scenarios/tuned/ (the last two behind their mode byte, see
# tests/fuzz/scenario_fuzz.cc) and tests/fuzz/corpus/ (kept reproducers). Any crash, sanitizer report or timeout fails; libFuzzer then writes
# the input to BUILD/artifacts/ and prints its path: copy it into tests/fuzz/corpus/ once
# fixed. New interesting inputs go to BUILD/corpus/, never into the source tree.
# Usage: scripts/fuzz.sh BUILD SECONDS
set -euo pipefail
build=${1:-build-fuzz}
seconds=${2:-60}
root=$(cd "$(dirname "$0")/.." && pwd)

if [ ! -f "$build/CMakeCache.txt" ]; then
  # NDEBUG on purpose: the release-like setting in which toml++ would turn its preconditions
  # into assumptions (see src/io/toml_parse.h). -g1: line tables only, to build faster.
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DRFPT_FUZZ=ON -DCMAKE_BUILD_TYPE=Fuzz \
    -DCMAKE_CXX_FLAGS_FUZZ="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_FUZZ="-O1 -g1 -DNDEBUG" > /dev/null
fi
cmake --build "$build" -j2 --target scenario_fuzz
mkdir -p "$build/corpus" "$build/artifacts"
# The sweep and gain files as inputs of their modes: the first byte \x01 or \x02.
rm -rf "$build/seeds"
mkdir -p "$build/seeds"
for f in "$root"/sweeps/*.toml; do
  { printf '\001'; cat "$f"; } > "$build/seeds/sweep_$(basename "$f")"
done
for f in "$root"/scenarios/tuned/*.toml; do
  { printf '\002'; cat "$f"; } > "$build/seeds/gains_$(basename "$f")"
done
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$root/tests/lsan.supp:print_suppressions=0
echo "fuzz: scenario_fuzz for ${seconds} s from scenarios/, sweeps/, scenarios/tuned/ and" \
  "tests/fuzz/corpus/"
"$build/bin/scenario_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/artifacts/" \
  "$build/corpus" "$root/tests/fuzz/corpus" "$root/scenarios" "$build/seeds" \
  2> "$build/fuzz.log" || {
  status=$?
  tail -n 60 "$build/fuzz.log" >&2
  echo "fuzz: FAILED (exit $status); the input is under $build/artifacts/" >&2
  exit 1
}
grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$build/fuzz.log" | tr '\n' ' '
echo
echo "fuzz: no crash, sanitizer report or timeout in ${seconds} s"
