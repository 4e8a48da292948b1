#!/usr/bin/env bash
# make bench: Google Benchmark's JSON in RESULTS/bench.json (step_bench) and
# RESULTS/bench_sweep.json (sweep_bench; RFPT_BENCH_SWEEP=0 skips it), the tables in
# RESULTS/bench.md and their ratios drawn in RESULTS/bench_ratios.{png,svg}.
set -euo pipefail
build=${1:-build}
results=${2:-results}
shift $(( $# < 2 ? $# : 2 ))  # the rest goes to step_bench
mkdir -p "$results"
tmp="$results/bench.json.tmp"
# Repetitions: the table shows the fastest of each benchmark's five, the one other work on
# the machine disturbed least (tools/bench_table.py --statistic median for medians).
"$build/bin/step_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=false \
  --benchmark_enable_random_interleaving=true \
  --benchmark_out="$tmp" --benchmark_out_format=json "$@"
mv "$tmp" "$results/bench.json"
sweep_args=()
if [ "${RFPT_BENCH_SWEEP:-1}" = 1 ]; then
  "$build/bin/sweep_bench" --benchmark_repetitions=3 --benchmark_out="$tmp" \
    --benchmark_out_format=json > /dev/null
  mv "$tmp" "$results/bench_sweep.json"
  sweep_args=(--sweep "$results/bench_sweep.json")
fi
/usr/bin/python3 tools/bench_table.py "$results/bench.json" "$results/bench.md" "${sweep_args[@]}" \
  --figure "$results/bench_ratios"
echo "wrote $results/bench.json and $results/bench.md" >&2
cat "$results/bench.md"
