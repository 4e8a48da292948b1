#!/usr/bin/env bash
# make sweep: every shipped sweep but the quick and the leaderboard ones (make leaderboard),
# into RESULTS/sweeps/<name>.sqlite (a re-run resumes), then its report and figures, then the
# results page if there is one.
set -euo pipefail
build=${1:-build}
results=${2:-results}
bin="$build/bin/rfptbench"
mkdir -p "$results/sweeps"
for f in sweeps/*.toml; do
  name=$(basename "$f" .toml)
  case "$name" in *-quick | leaderboard-*) continue ;; esac  # make leaderboard runs those
  echo "== rfptbench sweep $name"
  "$bin" sweep "$f" --jobs "${JOBS:-2}" --db "$results/sweeps/$name.sqlite"
  "$bin" sweep-report "$results/sweeps/$name.sqlite" > /dev/null
  /usr/bin/python3 tools/sweep_figures.py "$results/sweeps/$name"
done
if [ -f "$results/summary.json" ]; then /usr/bin/python3 tools/make_page.py "$results"; fi
