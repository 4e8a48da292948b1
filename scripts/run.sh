#!/usr/bin/env bash
# The main job on the built-in defaults; everything it writes goes under RESULTS.
set -euo pipefail
build=${1:-build}
results=${2:-results}
mkdir -p "$results"
"$build/bin/rfptbench" plant-check | tee "$results/plant_check.txt"
