#!/usr/bin/env bash
# Rough timings of the nodejs wasm build through the CLI (run `make build` first).
set -euo pipefail
TAG=bench
# shellcheck source=scripts/preamble.sh
source "$(dirname "${BASH_SOURCE[0]}")/preamble.sh"
t() { # t LABEL CMD...
  local t0 t1
  t0=$(date +%s.%N)
  "${@:2}" >/dev/null
  t1=$(date +%s.%N)
  printf '[bench] %-44s %6.2f s\n' "$1" "$(awk -v a="$t0" -v b="$t1" 'BEGIN{print b-a}')"
}
G=(node cli/geophase.mjs)
V=(--substrate viscous --drag-ratio 2 --waves 1)
t "version (startup + wasm load)"           "${G[@]}" version
t "connection"                              "${G[@]}" connection "${V[@]}" --w1 3 --w2 -2
t "height --grid 51"                        "${G[@]}" height "${V[@]}" --range 8 --grid 51
t "predict --amplitude 6 (grid 51)"         "${G[@]}" predict "${V[@]}" --amplitude 6
t "sweep --amplitudes 1:10:1"               "${G[@]}" sweep "${V[@]}" --amplitudes 1:10:1
for p in c-elegans sandfish shovelnose-subsurface shovelnose-surface sidewinder; do
  t "predict --preset $p (whole process)"   "${G[@]}" predict --preset "$p"
done
node scripts/bench-wasm.mjs
if [ -f ../shared/data/wormpose_sample_skeletons/skeletons_long.csv ]; then
  t "pca wormpose (1000 frames x 52 points)" "${G[@]}" pca ../shared/data/wormpose_sample_skeletons/skeletons_long.csv
fi
# PCA of 10^5 frames x 100 points from a 272 MiB CSV, through the CLI's chunked reading:
# CPU time and peak RSS of the whole process (bench/RESULTS.md, "PCA from CSV text").
node scripts/bench-pca.mjs
# wasm / native on the same rows and probes (bench/RESULTS.md, the "wasm / native" rows).
node scripts/bench-ratio.mjs
