#!/usr/bin/env bash
# Recompute the paper's figures and docs/REPRODUCTION.md with the node build of the crate
# (`make reproduce` runs `make build` first). Output directory: $1, default docs/reproduction.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
OUT="${1:-docs/reproduction}"
[ -f pkg-node/geophase.js ] || { echo "[reproduce] missing pkg-node: run make build" >&2; exit 1; }
[ -d ../shared/data ] || echo "[reproduce] note: ../shared/data not found; the PCA figure is skipped" >&2
t0=$(date +%s)
node cli/geophase.mjs reproduce --out "$OUT" > /dev/null
echo "[reproduce] wrote $OUT and $(dirname "$OUT")/REPRODUCTION.md in $(( $(date +%s) - t0 ))s"
