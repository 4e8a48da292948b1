#!/usr/bin/env bash
# Test fixture for the figure and page tests: a real but short results folder, made by the
# suite's own commands (compare and validate on the defaults cut to 2 s, two 2 s draft videos;
# compare on the chain's two scenarios, 2 s, in RESULTS-chain3, and on the arm's in
# RESULTS-arm; generic models, 0.5 s, in RESULTS-rigid*; a tiny sweep's report; a tiny
# leaderboard; a few benchmarks briefly).
set -euo pipefail
bin=$1
out=$2
rm -rf "$out" "$out-chain3" "$out-arm" "$out-rigid" "$out-rigid-pair" "$out-rigid-stem" \
  "$out-rigid-overview" "$out-sweep.toml" "$out-board.toml"
"$bin" compare --duration 2 --jobs 2 --out "$out" > /dev/null
"$bin" compare -s chain3-nominal,chain3-disturbed --duration 2 --jobs 2 --out "$out-chain3" \
  > /dev/null
"$bin" compare -s arm-nominal,arm-disturbed --duration 2 --jobs 2 --out "$out-arm" > /dev/null
# The generic plant (method §13), 0.5 s: one model; two models of one plant type ("rigid");
# two copies of one model file under one stem (a/arm.xml, b/arm.xml); no paper controller.
"$bin" compare -s spatial_arm3/nominal,spatial_arm3/disturbed -c pd,maidcr,rfpt-maidcr \
  --duration 0.5 --jobs 2 --out "$out-rigid" > /dev/null
"$bin" compare -s arm6/nominal,spatial_arm3/nominal -c maidcr,rfpt-maidcr --duration 0.5 \
  --jobs 2 --out "$out-rigid-pair" > /dev/null
data="$(cd "$(dirname "$0")/../.." && pwd)"
for d in a b; do
  mkdir -p "$out-rigid-stem/$d"
  cp "$data/models/spatial_arm3.xml" "$out-rigid-stem/$d/arm.xml"
  sed 's|^model = .*|model = "arm.xml"|' "$data/scenarios/spatial_arm3/nominal.toml" \
    > "$out-rigid-stem/$d/nominal.toml"
done
"$bin" compare -s "$out-rigid-stem/a/nominal.toml,$out-rigid-stem/b/nominal.toml" -c pd,maidcr \
  --duration 0.5 --jobs 2 --out "$out-rigid-stem/results" > /dev/null
"$bin" compare -s spatial_arm3/nominal -c pd,slotine-li --duration 0.5 --jobs 2 \
  --out "$out-rigid-overview" > /dev/null
"$bin" validate --jobs 2 --out "$out" > /dev/null
rc=0  # the shipped tuned gains (method §11); exit 3: a run diverged, which the page shows
# on make run's scenarios (nominal, disturbed and the robustness set: the widest table)
"$bin" compare --gains "$data/scenarios/tuned" -s nominal,disturbed,robustness --duration 2 \
  --replicate 1000 --jobs 2 --out "$out/tuned-gains" \
  > /dev/null 2>&1 || rc=$?
if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then exit "$rc"; fi
rc=0  # exit 3: a run diverged, which the page shows
"$bin" compare -c pd,rfpt,rfpt-maidcr -s robustness --duration 1 --jobs 2 \
  --out "$out/robustness" > /dev/null 2>&1 || rc=$?
if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then exit "$rc"; fi
# A tiny sweep (method §10), its report and figures, as make run makes them.
tools="$(cd "$(dirname "$0")/../../tools" && pwd)"
cat > "$out-sweep.toml" <<'TOML'
description = "page fixture: two noise levels, two controllers, two replicates, 0.5 s"
scenario = "noise"
controllers = ["pd", "rfpt-maidcr"]
replicates = 2
duration = 0.5
[[axis]]
key = "sensor.noise_qd"
values = [1e-4, 1e-3]
TOML
mkdir -p "$out/sweeps"
"$bin" sweep "$out-sweep.toml" --jobs 2 --db "$out/sweeps/tiny.sqlite" > /dev/null 2>&1
"$bin" sweep-report "$out/sweeps/tiny.sqlite" --metrics rms_e,tv_F > /dev/null
/usr/bin/python3 "$tools/sweep_figures.py" "$out/sweeps/tiny" > /dev/null
# A tiny leaderboard (method §10.1) over a scenario list, its figures, as make run makes them.
cat > "$out-board.toml" <<'TOML'
description = "page fixture: two scenarios, three controllers, two replicates, 0.5 s"
scenario = ["nominal", "noise"]
controllers = ["pd", "ct", "rfpt-maidcr"]
replicates = 2
duration = 0.5
TOML
mkdir -p "$out/leaderboard"
"$bin" sweep "$out-board.toml" --jobs 2 --db "$out/leaderboard/tiny.sqlite" > /dev/null 2>&1
"$bin" leaderboard "$out/leaderboard/tiny.sqlite" --out "$out/leaderboard/tiny" > /dev/null
/usr/bin/python3 "$tools/leaderboard_figures.py" "$out/leaderboard/tiny" > /dev/null
# The run-time section: a few of step_bench's benchmarks, briefly, table and figure.
step_bench="$(dirname "$bin")/step_bench"
if [ -x "$step_bench" ]; then
  "$step_bench" --benchmark_filter='BM_BareStep|BM_ClosedLoopStep/' --benchmark_min_time=0.01 \
    --benchmark_out="$out/bench.json" --benchmark_out_format=json > /dev/null
  /usr/bin/python3 "$tools/bench_table.py" "$out/bench.json" "$out/bench.md" \
    --figure "$out/bench_ratios"
fi
for s in nominal disturbed; do
  "$bin" render -s "$s" -c pd,aidcr,rfpt-maidcr --duration 2 --width 960 --height 360 \
    --quality draft -o "$out/videos/$s.mp4" > /dev/null
done
echo "make_results: wrote $out, $out-chain3, $out-arm and $out-rigid*"
