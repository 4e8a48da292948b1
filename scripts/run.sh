#!/usr/bin/env bash
# The main job on the built-in defaults; everything it writes goes under RESULTS.
set -euo pipefail
build=${1:-build}
results=${2:-results}
bin="$build/bin/rfptbench"
mkdir -p "$results"

echo "== rfptbench compare: 7 controllers x 2 scenarios, 20 s each"
"$bin" compare --out "$results" --jobs 2
echo
echo "== rfptbench validate: the paper's claims (SPEC §7)"
"$bin" validate --out "$results" --jobs 2
