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

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy (native, all targets)"
cargo clippy --all-targets -- -D warnings

step "cargo clippy (wasm32 library)"
cargo clippy --lib --target wasm32-unknown-unknown -- -D warnings

# The snapshot tests render with wgpu on the CPU: Debian's lavapipe Vulkan driver.
if ! ls /usr/share/vulkan/icd.d/lvp_icd*.json >/dev/null 2>&1; then
  step "installing mesa-vulkan-drivers (lavapipe) for the snapshot tests"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
  $SUDO apt-get update
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y mesa-vulkan-drivers
fi

step "cargo test"
cargo test

if [ -f web/ci.sh ]; then
  step "web build and browser test"
  bash web/ci.sh
else
  step "cargo build (wasm32 library)"
  cargo build --lib --release --target wasm32-unknown-unknown
fi
step "all checks passed"
