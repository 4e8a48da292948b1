#!/usr/bin/env bash
# Test fixture for the figure and page tests: a real but short results folder, made by the
# suite's own commands (compare and validate on the defaults cut to 2 s, two 2 s draft videos;
# compare on the chain's two scenarios, 2 s, in RESULTS-chain3).
set -euo pipefail
bin=$1
out=$2
rm -rf "$out" "$out-chain3"
"$bin" compare --duration 2 --jobs 2 --out "$out" > /dev/null
"$bin" compare -s chain3-nominal,chain3-disturbed --duration 2 --jobs 2 --out "$out-chain3" \
  > /dev/null
"$bin" validate --jobs 2 --out "$out" > /dev/null
for s in nominal disturbed; do
  "$bin" render -s "$s" -c pd,aidcr,rfpt-maidcr --duration 2 --width 960 --height 360 \
    --quality draft -o "$out/videos/$s.mp4" > /dev/null
done
echo "make_results: wrote $out and $out-chain3"
