#!/usr/bin/env bash
# Run every test of geophase, one timed step after another, and print a summary.
# Exits non-zero if any step fails. Steps (names for GEOPHASE_TEST_STEPS, space separated):
#   native   cargo fmt --check (workspace and fuzz/), cargo clippy --all-targets -D warnings,
#            cargo test --workspace, then cargo doc with -D warnings     (native Rust)
#   wasm-node    cargo clippy for wasm32 (the bindings) with -D warnings, then
#                cargo test --target wasm32-unknown-unknown -p geophase  (wasm-bindgen tests in node), then its cargo doc with -D warnings
#   wasm-browser the same in headless Chromium (WASM_BINDGEN_USE_BROWSER=1)
#   wasm-pack    wasm-pack test --headless --chrome crate
#   cli      node --test tests/node/      (the node CLI, against pkg-node)
#   e2e      node --test tests/e2e/       (playwright-core + Chromium, against www/)
#   setup and build come first (scripts/setup.sh test, scripts/build.sh); if either fails, stop.
set -uo pipefail

TAG=test
# shellcheck source=scripts/preamble.sh
source "$(dirname "${BASH_SOURCE[0]}")/preamble.sh"
export CHROMEDRIVER="${CHROMEDRIVER:-/usr/bin/chromedriver}"
# Physics tests are heavier than the runner's 20 s default.
export WASM_BINDGEN_TEST_TIMEOUT="${WASM_BINDGEN_TEST_TIMEOUT:-600}"
STEP_TIMEOUT="${GEOPHASE_STEP_TIMEOUT:-1500}"   # seconds per step, so a hang cannot eat CI
STEPS="${GEOPHASE_TEST_STEPS:-setup build native wasm-node wasm-browser wasm-pack cli e2e}"
export RUNNER=CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER

run_setup()        { bash scripts/setup.sh test; }
run_build()        { bash scripts/build.sh; }

# fmt and clippy run first, so that a formatting or lint failure stops the step before the
# much longer tests.
run_native()       { cargo fmt --all --check && (cd fuzz && cargo fmt --check) \
                       && cargo clippy --workspace --all-targets -- -D warnings \
                       && cargo test --workspace --no-fail-fast \
                       && RUSTDOCFLAGS="-D warnings" cargo doc -p geophase --no-deps; }
run_wasm-node()    { cargo clippy --target wasm32-unknown-unknown -p geophase --lib --tests -- -D warnings \
                       && env "$RUNNER=wasm-bindgen-test-runner" \
                       cargo test --target wasm32-unknown-unknown -p geophase --no-fail-fast \
                       && RUSTDOCFLAGS="-D warnings" cargo doc -p geophase --no-deps --target wasm32-unknown-unknown; }
run_wasm-browser() { env "$RUNNER=wasm-bindgen-test-runner" WASM_BINDGEN_USE_BROWSER=1 \
                       cargo test --target wasm32-unknown-unknown -p geophase --no-fail-fast; }
# wasm-pack sets WASM_BINDGEN_TEST_ONLY_WEB but not the browser mode itself; without it the
# runner would pick node and skip every test.
run_wasm-pack()    { env WASM_BINDGEN_USE_BROWSER=1 wasm-pack test --headless --chrome crate; }
run_cli()          { node --test --test-reporter=spec tests/node/; }
run_e2e()          { node --test --test-reporter=spec --test-concurrency=1 tests/e2e/; }

declare -a SUMMARY=()
FAILED=0
for step in $STEPS; do
  if ! declare -F "run_$step" >/dev/null; then
    echo "[test] unknown step '$step'" >&2; exit 2
  fi
  printf '\n[test] ===== %s =====\n' "$step"
  t0=$(date +%s)
  # Run the function in a child bash so `timeout` can kill the whole step.
  timeout --foreground -k 10 "$STEP_TIMEOUT" bash -c "$(declare -f "run_$step"); run_$step"
  rc=$?
  dt=$(( $(date +%s) - t0 ))
  if [ $rc -eq 0 ]; then status=ok; else status="FAILED (exit $rc)"; FAILED=1; fi
  [ $rc -eq 124 ] && status="TIMEOUT after ${STEP_TIMEOUT}s"
  printf '[test] %-13s %s in %ds\n' "$step" "$status" "$dt"
  SUMMARY+=("$(printf '%-13s %6ds  %s' "$step" "$dt" "$status")")
  if [ $rc -ne 0 ] && { [ "$step" = setup ] || [ "$step" = build ]; }; then
    echo "[test] $step failed: not running the remaining steps" >&2
    break
  fi
done

printf '\n[test] summary\n'
for line in "${SUMMARY[@]}"; do printf '[test]   %s\n' "$line"; done
if [ $FAILED -ne 0 ]; then echo "[test] some steps FAILED" >&2; exit 1; fi
echo "[test] all steps passed"
