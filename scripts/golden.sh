#!/usr/bin/env bash
# Save the JSON output of a fixed set of CLI commands into DIR, one file per command, so that
# a refactoring can be shown to leave every number unchanged: run it before and after, then
# `diff -r BEFORE AFTER`. Usage: scripts/golden.sh DIR   (needs `make build` first)
set -euo pipefail
OUT="$(realpath -m "${1:?usage: scripts/golden.sh DIR}")"
TAG=golden
# shellcheck source=scripts/preamble.sh
source "$(dirname "${BASH_SOURCE[0]}")/preamble.sh"
DATA="$ROOT/../shared/data"
mkdir -p "$OUT"
# File names are echoed in the output: run from the data folder so they do not depend on
# where the checkout lives.
cd "$DATA"
run() { # run NAME ARGS...
  local name="$1"; shift
  node "$ROOT/cli/geophase.mjs" "$@" > "$OUT/$name.json" 2> "$OUT/$name.err" || echo "exit $?" >> "$OUT/$name.err"
}
for p in c-elegans sandfish shovelnose-subsurface shovelnose-surface sidewinder; do
  run "predict-$p" predict --preset "$p"
done
run pca-worm pca "wormpose_sample_skeletons/skeletons_long.csv" --template --cycles
run pca-lamprey pca "lamprey_midline_tytell/lamprey_midline.wcon" --template
run pca-wcon pca "wcon_examples_trackercommons/intermediate.wcon"
run height-mpc-viscous height --substrate viscous --frame mpc --range 9 --grid 31
run height-mpc-sandfish height --preset sandfish --frame mpc --range 7 --grid 15
run curve-offset curve --substrate viscous --kind offset --amplitude 6 --samples 5 --rft
run curve-amplitude curve --preset sandfish --kind amplitude --samples 4 --grid 15
run sweep-viscous sweep --substrate viscous --amplitudes 2:8:2
run optimize-viscous optimize --substrate viscous --objective x --order 2
run gait-integral gait-integral --substrate viscous --gait ellipse:5,3,0.4 --rft
