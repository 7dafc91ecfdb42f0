#!/usr/bin/env bash
# Install what is missing, skipping whatever is already there, and time each step.
#
#   bash scripts/setup.sh serve   what building and serving the page needs (`make serve`):
#     - the wasm32-unknown-unknown Rust target                         (rustup)
#     - wasm-bindgen-cli at the version pinned in crate/Cargo.toml     (cargo install, ~4 min)
#     - binaryen (wasm-opt), the one npm dependency                    (npm ci --omit=dev)
#   bash scripts/setup.sh target  only the Rust target (what compiling the wasm needs)
#   bash scripts/setup.sh tools   only wasm-bindgen-cli and binaryen (what the build needs after
#                                 compiling; scripts/build.sh installs them while it compiles)
#   bash scripts/setup.sh test    the serve part, then what only the tests need (`make test`):
#     - wasm-pack                                                      (cargo install --locked, ~2 min)
#     - chromium + chromedriver for headless tests                     (apt-get, needs root or sudo)
#     - the npm devDependencies: playwright-core                       (npm ci)
#
# Idempotent: a second run only checks and prints "ok" lines.
set -euo pipefail

TAG=setup
# shellcheck source=scripts/preamble.sh
source "$(dirname "${BASH_SOURCE[0]}")/preamble.sh"

PART="${1:-serve}"
case "$PART" in serve|test|target|tools) ;; *) die "usage: scripts/setup.sh [serve|test|target|tools] (got '$PART')" ;; esac

# step NAME CHECK INSTALL...: "ok: NAME" when CHECK passes, else INSTALL, timed, then CHECK again.
step() {
  local name="$1" check="$2"; shift 2
  if "$check"; then say "ok: $name"; return; fi
  say "installing $name: $*"
  local t0=$SECONDS
  "$@"
  "$check" || die "$name still missing after: $*"
  say "installed $name in $(( SECONDS - t0 )) s"
}

# The wasm-bindgen CLI must match the library exactly: read the `=x.y.z` pin.
WB_VERSION="$(sed -n 's/^wasm-bindgen *= *"=\([0-9.]*\)".*/\1/p' crate/Cargo.toml | head -n1)"
[ -n "$WB_VERSION" ] || die "could not read the wasm-bindgen pin (=x.y.z) from crate/Cargo.toml"

command -v cargo >/dev/null || die "cargo not found: install Rust stable (https://rustup.rs) first"
command -v node >/dev/null || die "node not found: install Node.js 20 first"
command -v npm >/dev/null || die "npm not found: install Node.js 20 (with npm) first"
NODE_MAJOR="$(node -p 'process.versions.node.split(".")[0]')"
[ "$NODE_MAJOR" -ge 18 ] || die "node >= 18 needed (found $(node --version))"
say "part '$PART'"
T0=$SECONDS

# --- serve part: the target, then the tools ------------------------------------------------
have_target() { rustup target list --installed | grep -qx wasm32-unknown-unknown; }
install_target() {
  if command -v rustup >/dev/null; then
    step "rust target wasm32-unknown-unknown" have_target rustup target add wasm32-unknown-unknown
  else
    # Without rustup we cannot add targets; a distro rust may still ship it.
    rustc --print target-list | grep -qx wasm32-unknown-unknown \
      || die "rustup not found and wasm32-unknown-unknown not available"
    say "warning: rustup not found; assuming the wasm32-unknown-unknown std is installed"
  fi
}
[ "$PART" = tools ] || install_target
[ "$PART" = target ] && { say "done in $(( SECONDS - T0 )) s"; exit 0; }

# wasm-bindgen-cli brings wasm-bindgen (the build) and wasm-bindgen-test-runner (the tests).
have_wb() {
  command -v wasm-bindgen >/dev/null && command -v wasm-bindgen-test-runner >/dev/null \
    && [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" = "$WB_VERSION" ]
}
# Not --locked: the CLI's own lock file does not build on current stable. No default features:
# they are TLS for the test runner's downloads (rustls with aws-lc-rs, a C build of its own),
# which the build does not use and the tests do not need (chromedriver is on localhost, over
# plain HTTP).
step "wasm-bindgen-cli $WB_VERSION" have_wb cargo install wasm-bindgen-cli --version "$WB_VERSION" --no-default-features --force

# node packages pinned in package.json (locked in package-lock.json); $1 = the key to check.
node_ok() {
  node -e '
    const fs = require("fs");
    const want = JSON.parse(fs.readFileSync("package.json", "utf8"))[process.argv[1]] ?? {};
    for (const [name, version] of Object.entries(want)) {
      const p = `node_modules/${name}/package.json`;
      if (!fs.existsSync(p) || JSON.parse(fs.readFileSync(p, "utf8")).version !== version) process.exit(1);
    }' "$1" 2>/dev/null
}
have_binaryen() { node_ok dependencies; }
step "binaryen (wasm-opt, npm)" have_binaryen npm ci --omit=dev --no-audit --no-fund

if [ "$PART" = test ]; then
  # --- test part ---------------------------------------------------------------------------
  have_wasm_pack() { command -v wasm-pack >/dev/null; }
  step "wasm-pack" have_wasm_pack cargo install wasm-pack --locked

  have_chromium() { [ -x /usr/bin/chromium ] && [ -x /usr/bin/chromedriver ]; }
  SUDO=""
  if ! have_chromium && [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || die "chromium missing and not root (and no sudo): apt-get install chromium chromium-driver"
    SUDO="sudo"
  fi
  apt_chromium() {
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -q
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium chromium-driver
  }
  step "chromium and chromedriver (apt-get)" have_chromium apt_chromium

  # npm ci installs the whole lock file (binaryen too) into a fresh node_modules.
  have_node_dev() { node_ok dependencies && node_ok devDependencies; }
  step "playwright-core (npm)" have_node_dev npm ci --no-audit --no-fund
fi

say "done in $(( SECONDS - T0 )) s"
