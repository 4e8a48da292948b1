#!/usr/bin/env bash
# make run: the main job on the built-in defaults; everything it writes goes under RESULTS.
set -euo pipefail
build=${1:-build}
results=${2:-results}
bin="$build/bin/rfptbench"
mkdir -p "$results"

controllers=$("$bin" describe --json | /usr/bin/python3 -c \
  'import json, sys; print(len(json.load(sys.stdin)["controllers"]))')
echo "== rfptbench compare: $controllers controllers x 2 scenarios, 20 s each"
"$bin" compare --out "$results" --jobs 2
echo
echo "== rfptbench compare --gains scenarios/tuned: the shipped tuned gains (make tune) on"
echo "   nominal, disturbed and the robustness set, held-out replicate 1000"
rc=0  # exit 3: a tuned run diverged (tuning saw 5 s runs, these are 20 s); the page shows it
"$bin" compare --gains scenarios/tuned -s nominal,disturbed,robustness --replicate 1000 \
  --out "$results/tuned-gains" --jobs 2 || rc=$?
if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then exit "$rc"; fi
echo
echo "== rfptbench compare -s robustness: method §9's scenarios (exit 3 = some runs diverged)"
rc=0
"$bin" compare -s robustness --out "$results/robustness" --jobs 2 || rc=$?
if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then exit "$rc"; fi
echo
echo "== rfptbench sweep noise-qd-quick: a reduced sweep (method §10), its report and figures"
rm -f "$results/sweeps/noise-qd-quick.sqlite" "$results/sweeps/noise-qd-quick.sqlite-wal" \
  "$results/sweeps/noise-qd-quick.sqlite-shm"   # a fresh store: this build's numbers
"$bin" sweep noise-qd-quick --jobs 2 --db "$results/sweeps/noise-qd-quick.sqlite"
"$bin" sweep-report "$results/sweeps/noise-qd-quick.sqlite" --metrics rms_e,max_e,tv_F \
  > /dev/null
/usr/bin/python3 tools/sweep_figures.py "$results/sweeps/noise-qd-quick"
echo
echo "== rfptbench leaderboard: method §10.1 on reduced sweeps of coupled_vdp and planar_arm2"
echo "   (every scenario × every controller × 3 replicates, 10 s; make leaderboard: the full ones)"
bash scripts/leaderboard.sh "$build" "$results" quick
echo
echo "== rfptbench validate: the paper's claims (method §7)"
status=0
"$bin" validate --out "$results" --jobs 2 || status=$?
echo
echo "== run time: Google Benchmark, short (make bench for the full set)"
bash scripts/bench.sh "$build" "$results" --benchmark_filter=-BM_Episode --benchmark_min_time=0.2 \
  > "$results/bench.log"
cat "$results/bench.md"
echo
echo "== videos: pd, aidcr, rfpt-maidcr side by side, 20 s, 30 fps"
for s in nominal disturbed; do
  "$bin" render -s "$s" -c pd,aidcr,rfpt-maidcr -o "$results/videos/$s.mp4"
done
echo
echo "== figures and the results page"
/usr/bin/python3 tools/figures.py --rfptbench "$bin" "$results"
/usr/bin/python3 tools/make_page.py --rfptbench "$bin" "$results"
echo
echo "Open $(realpath "$results/index.html")"
exit "$status"
