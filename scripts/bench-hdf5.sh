#!/usr/bin/env bash
# The same 10^5-frame DeepLabCut data as CSV and as the .h5 DeepLabCut writes (pandas
# `to_hdf(key="df_with_missing", format="table")`), loaded by the CLI's `pca`: wall time and
# peak memory (GNU time's maximum resident set size) of each; then the page, the same files
# through its file input in headless Chromium (scripts/bench-hdf5-page.mjs).
#   bash scripts/bench-hdf5.sh [FRAMES]        default 100000
# Needs python3 with venv (h5py, pandas and tables are installed from PyPI into a venv under
# /tmp, never into the repository) and `make build`. The data: an 8-point serpenoid swimmer,
# 1.5 waves, travelling one wavelength every 30 frames, in pixels, with likelihood 1.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
FRAMES="${1:-100000}"
VENV="${GEOPHASE_BENCH_VENV:-/tmp/geophase-bench-venv}"
OUT="$(mktemp -d /tmp/geophase-bench-hdf5.XXXXXX)"
trap 'rm -rf "$OUT"' EXIT
[ -x "$VENV/bin/python" ] || python3 -m venv "$VENV"
"$VENV/bin/pip" install --quiet numpy pandas tables
"$VENV/bin/python" - "$FRAMES" "$OUT" <<'PY'
import sys, numpy as np, pandas as pd
frames, out = int(sys.argv[1]), sys.argv[2]
m, L = 8, 200.0
s = np.linspace(0, 1, m)
k = np.arange(frames)[:, None]
theta = 0.8 * np.cos(2 * np.pi * (1.5 * s[None, :] - k / 30.0))
ds = L / (m - 1)
x = np.concatenate([np.zeros((frames, 1)), np.cumsum(ds * np.cos(theta[:, 1:]), axis=1)], axis=1) + 100
y = np.concatenate([np.zeros((frames, 1)), np.cumsum(ds * np.sin(theta[:, 1:]), axis=1)], axis=1) + 100
cols = pd.MultiIndex.from_product([["bench"], [f"p{j}" for j in range(m)], ["x", "y", "likelihood"]],
                                  names=["scorer", "bodyparts", "coords"])
data = np.stack([x, y, np.ones_like(x)], axis=2).reshape(frames, -1)
df = pd.DataFrame(data, columns=cols)
df.to_csv(f"{out}/bench.csv")
df.to_hdf(f"{out}/bench.h5", key="df_with_missing", format="table", mode="w")
PY
for f in bench.csv bench.h5; do
  size=$(stat -c %s "$OUT/$f")
  /usr/bin/time -f "$f: $size bytes, %e s, peak RSS %M KiB" node "$ROOT/cli/geophase.mjs" pca "$OUT/$f" --points 8 > "$OUT/$f.json"
  node -e 'const r = JSON.parse(require("fs").readFileSync(process.argv[1])); console.log(`  frames_used ${r.frames_used}, variance ${r.variance_fraction.slice(0, 2).map((v) => v.toFixed(6)).join(" ")}`)' "$OUT/$f.json"
done
# The page: the same two files through its file input (load to PCA on screen, Chromium memory).
node "$ROOT/scripts/bench-hdf5-page.mjs" "$OUT/bench.csv" "$OUT/bench.h5"
