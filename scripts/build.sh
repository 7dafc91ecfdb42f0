#!/usr/bin/env bash
# Build the geophase wasm once and generate both JS bindings from it:
#   www/pkg/   --target web     (ES module, used by the page and its workers; no TypeScript
#              declarations, so that www/ is exactly the hostable site)
#   pkg-node/  --target nodejs  (CommonJS, used by the CLI cli/geophase.mjs)
# then shrink both with wasm-opt from the npm `binaryen` package (Debian's binaryen 108
# corrupts wasm-bindgen output, so it is never used). Set GEOPHASE_NO_WASM_OPT=1 to skip.
set -euo pipefail

TAG=build
# shellcheck source=scripts/preamble.sh
source "$(dirname "${BASH_SOURCE[0]}")/preamble.sh"


TARGET_DIR="${CARGO_TARGET_DIR:-$ROOT/target}"
WASM="$TARGET_DIR/wasm32-unknown-unknown/release/geophase.wasm"

# Setup overlaps the compile: the Rust target first (the compile needs it), then
# wasm-bindgen-cli and binaryen install in the background while cargo compiles the wasm. On a
# fresh machine both take minutes, and the compile's last minutes (lto, one codegen unit) keep
# only one core busy, so the overlap shortens a first `make serve` by about the shorter of the two.
bash scripts/setup.sh target
bash scripts/setup.sh tools &
TOOLS=$!
say "cargo build --release --target wasm32-unknown-unknown -p geophase"
if ! cargo build --release --target wasm32-unknown-unknown -p geophase; then
  wait "$TOOLS" || true
  die "cargo build failed"
fi
[ -f "$WASM" ] || die "missing $WASM after cargo build"
wait "$TOOLS" || die "setup of wasm-bindgen-cli / binaryen failed (scripts/setup.sh tools)"

command -v wasm-bindgen >/dev/null || die "wasm-bindgen not on PATH (run scripts/setup.sh)"

gen() { # gen TARGET OUTDIR [FLAGS...]
  local tmp="$2.tmp"
  rm -rf "$tmp"
  wasm-bindgen --target "$1" --out-dir "$tmp" --out-name geophase "${@:3}" "$WASM"
  rm -rf "$2"
  mv "$tmp" "$2"
}
say "wasm-bindgen --target web    -> www/pkg"
gen web www/pkg --no-typescript
say "wasm-bindgen --target nodejs -> pkg-node"
gen nodejs pkg-node
# The nodejs target is CommonJS; say so, so that an enclosing "type": "module" cannot break it.
printf '{\n  "type": "commonjs"\n}\n' > pkg-node/package.json

WASM_OPT="$ROOT/node_modules/.bin/wasm-opt"
# Features that stable Rust emits for wasm32-unknown-unknown by default (LLVM 19+), and
# simd128, which .cargo/config.toml turns on; wasm-opt must accept them, and must not
# introduce any others.
FEATURES=(--enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext
          --enable-mutable-globals --enable-reference-types --enable-multivalue --enable-simd)
# Functions kept as calls of their own (wasm-opt inlines every function that has one caller):
# V8 runs a wasm call that began in its baseline tier there to its end (it has no on-stack
# replacement for wasm), so per-item work inlined into a loop entered once never reaches the
# optimising tier. Patterns match the functions' names; each is explained where it is defined
# (pooling.rs: FrameWork::frame, the per-frame resampling of the pca command).
NO_INLINE=(--no-inline='*pooling::FrameWork::frame*')
opt() { # opt FILE
  local f="$1" before after
  before=$(stat -c %s "$f")
  if "$WASM_OPT" "${NO_INLINE[@]}" -O3 "${FEATURES[@]}" "$f" -o "$f.opt" 2>"$f.opt.log"; then
    mv "$f.opt" "$f"; rm -f "$f.opt.log"
    after=$(stat -c %s "$f")
    say "wasm-opt -O3 $(basename "$(dirname "$f")")/$(basename "$f"): $before -> $after bytes"
  else
    say "warning: wasm-opt failed on $f (kept the unoptimised file): $(head -c 400 "$f.opt.log")"
    rm -f "$f.opt" "$f.opt.log"
  fi
}
if [ "${GEOPHASE_NO_WASM_OPT:-0}" = 1 ]; then
  say "GEOPHASE_NO_WASM_OPT=1: skipping wasm-opt"
elif [ -x "$WASM_OPT" ]; then
  # Both targets get the same wasm from wasm-bindgen (only the JS glue differs): optimise it
  # once (a minute and a half on a busy 2-core machine) and copy it.
  if cmp -s www/pkg/geophase_bg.wasm pkg-node/geophase_bg.wasm; then
    opt www/pkg/geophase_bg.wasm
    cp www/pkg/geophase_bg.wasm pkg-node/geophase_bg.wasm
  else
    opt www/pkg/geophase_bg.wasm
    opt pkg-node/geophase_bg.wasm
  fi
else
  say "warning: $WASM_OPT not found (run scripts/setup.sh); wasm left unoptimised"
fi

# Smoke check: the node build loads and answers version().
node -e 'const g = require("./pkg-node/geophase.js");
  if (typeof g.version === "function") console.log("[build] node build loads, version " + g.version());
  else console.log("[build] node build loads (no version() export yet)");'
say "done: www/ is the site, ready to serve or copy; pkg-node/ serves the CLI"
