# Sourced by every scripts/*.sh: the repository root as the working directory, cargo's bin on
# PATH, and `say` / `die` printing with the script's tag ([TAG] ..., set TAG before sourcing).
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
export PATH="$HOME/.cargo/bin:$PATH"
say() { printf '[%s] %s\n' "${TAG:-geophase}" "$*"; }
die() { printf '[%s] error: %s\n' "${TAG:-geophase}" "$*" >&2; exit 1; }
# A RUSTFLAGS variable would replace the per-target flags of .cargo/config.toml (wasm32's
# simd128, which the wasm tests check), so the project's scripts build without it.
if [ -n "${RUSTFLAGS:-}" ]; then
  say "ignoring RUSTFLAGS=$RUSTFLAGS (it would replace the wasm32 flags of .cargo/config.toml)"
fi
unset RUSTFLAGS
