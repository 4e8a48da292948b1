#!/usr/bin/env bash
# make leaderboard: the shipped leaderboard sweeps (sweeps/leaderboard-<plant>.toml, and
# coupled_vdp-lqr: the paper's plant on the shipped lqr-tuned gains) into
# RESULTS/leaderboard/<plant>.sqlite (a re-run resumes), then `rfptbench leaderboard` on each
# store into RESULTS/leaderboard/<plant>/ and its figures; then the results page if there is
# one. With "quick" (make run): the reduced sweeps/leaderboard-<plant>-quick.toml instead,
# into fresh stores RESULTS/leaderboard/<plant>-quick.sqlite and folders <plant>-quick/.
set -euo pipefail
build=${1:-build}
results=${2:-results}
quick=${3:-}
bin="$build/bin/rfptbench"
mkdir -p "$results/leaderboard"
for plant in coupled_vdp planar_arm2 coupled_vdp-lqr; do
  name="$plant${quick:+-quick}"
  db="$results/leaderboard/$name.sqlite"
  if [ -n "$quick" ]; then rm -f "$db" "$db-wal" "$db-shm"; fi  # this build's numbers
  echo "== rfptbench sweep leaderboard-$name"
  "$bin" sweep "leaderboard-$name" --jobs "${JOBS:-2}" --db "$db"
  echo "== rfptbench leaderboard $db"
  "$bin" leaderboard "$db" --out "$results/leaderboard/$name" | head -n 3
  /usr/bin/python3 tools/leaderboard_figures.py "$results/leaderboard/$name"
done
if [ -z "$quick" ] && [ -f "$results/summary.json" ]; then
  /usr/bin/python3 tools/make_page.py "$results"
fi
