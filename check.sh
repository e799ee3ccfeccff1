#!/usr/bin/env bash
# Every check a developer and CI run: toolchain set-up, format, lints, all tests, the wasm build
# of the library, and (once the web app exists) the page build and its browser test.
set -euo pipefail
cd "$(dirname "$0")"
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
# Each step's heading gives the time since the start, so a slow step shows at once.
step() { printf '== [%dm%02ds] %s\n' $((SECONDS / 60)) $((SECONDS % 60)) "$*"; }
SECONDS=0

step "toolchain"
rustup component add rustfmt clippy >/dev/null 2>&1 || rustup component add rustfmt clippy
rustup target add wasm32-unknown-unknown >/dev/null 2>&1 || rustup target add wasm32-unknown-unknown

# The system packages later steps need — Debian's lavapipe Vulkan driver (the snapshot tests
# render with wgpu on the CPU), Chromium and binaryen (the page) — and the browser test's npm
# packages are fetched in the background while the lints compile. One apt-get for all (apt takes
# one at a time); should it fail, web/ci.sh and web/tools.sh try their own packages again.
SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
missing=()
ls /usr/share/vulkan/icd.d/lvp_icd*.json >/dev/null 2>&1 || missing+=(mesa-vulkan-drivers)
if [ -f web/ci.sh ]; then
  command -v chromium >/dev/null || missing+=(chromium)
  command -v wasm-opt >/dev/null || missing+=(binaryen)
fi
FETCH_LOG=$(mktemp)
FETCH_PIDS=()
# Exists once apt is done (the page's chain waits for it: binaryen, and apt takes one at a time).
APT_DONE=$(mktemp -u)
if [ ${#missing[@]} -gt 0 ]; then
  step "installing ${missing[*]} from apt (in the background)"
  (
    rc=0
    { $SUDO apt-get update &&
      $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}"; } \
      >>"$FETCH_LOG" 2>&1 || rc=$?
    touch "$APT_DONE"
    exit "$rc"
  ) &
  FETCH_PIDS+=($!)
else
  touch "$APT_DONE"
fi
if [ -f web/package-lock.json ] && ! (cd web && npm ls --all >/dev/null 2>&1); then
  step "npm ci for the browser test (in the background)"
  (cd web && npm ci --no-audit --no-fund) >>"$FETCH_LOG" 2>&1 &
  FETCH_PIDS+=($!)
fi
# Waits for the background installs; a failure is reported and left to the later steps.
fetched() {
  local failed=0
  for pid in "${FETCH_PIDS[@]}"; do wait "$pid" || failed=1; done
  FETCH_PIDS=()
  if [ "$failed" = 1 ]; then
    echo "== a background install failed (the later steps try again):" >&2
    cat "$FETCH_LOG" >&2
  fi
}

step "cargo fmt --check"
cargo fmt --all -- --check

# The page's chain (the wasm32 lints, the release wasm, the page) shares no build with the
# native one: it runs beside it, in its own build directory (cargo locks a build directory per
# build), on the core the native build leaves idle in its serial stretches (the library's front
# end, each test binary's link). Its log is printed when it is waited for.
PAGE_TARGET="$PWD/target/page"
PAGE_LOG=$(mktemp)
PAGE_PID=""
if [ -f web/ci.sh ]; then
  step "the page's chain (wasm32 lints, release wasm, page) in the background"
  (
    step "cargo clippy (wasm32 library)"
    CARGO_TARGET_DIR="$PAGE_TARGET" cargo clippy --lib --target wasm32-unknown-unknown -- -D warnings
    while [ ! -e "$APT_DONE" ]; do sleep 2; done
    step "the page: web/build.sh"
    CARGO_TARGET_DIR="$PAGE_TARGET" bash web/build.sh
    step "the page's chain is done"
  ) >"$PAGE_LOG" 2>&1 &
  PAGE_PID=$!
fi

step "cargo clippy (native, all targets)"
cargo clippy --all-targets -- -D warnings

if [ -z "$PAGE_PID" ]; then
  step "cargo clippy (wasm32 library)"
  cargo clippy --lib --target wasm32-unknown-unknown -- -D warnings
fi

fetched
if ! ls /usr/share/vulkan/icd.d/lvp_icd*.json >/dev/null 2>&1; then
  step "installing mesa-vulkan-drivers (lavapipe) for the snapshot tests"
  $SUDO apt-get update
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y mesa-vulkan-drivers
fi

step "cargo test"
cargo test

if [ -n "$PAGE_PID" ]; then
  step "waiting for the page's chain"
  if ! wait "$PAGE_PID"; then
    cat "$PAGE_LOG"
    echo "== the page's chain failed (its log above)" >&2
    exit 1
  fi
  sed 's/^/   page | /' "$PAGE_LOG"
  step "web: the browser test of the page built"
  BEAMRIDE_DIST="$PAGE_TARGET/web/dist" bash web/ci.sh
else
  step "cargo build (wasm32 library)"
  cargo build --lib --release --target wasm32-unknown-unknown
fi
step "all checks passed"
