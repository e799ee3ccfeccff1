#!/usr/bin/env bash
# The web part of CI, from a fresh machine: installs what the page needs (wasm32 target,
# wasm-bindgen-cli at exactly the Cargo.lock version, Debian's chromium, the npm packages of the
# e2e test), builds the page and the native CLI, and runs the browser end-to-end test.
# Idempotent: each install is skipped when already in place. Honours CARGO_TARGET_DIR.
set -euo pipefail
# shellcheck source=web/env.sh
source "$(dirname "$0")/env.sh"
step() { echo "== web/ci.sh: $*"; }

# 1–2. The wasm target and wasm-bindgen-cli: web/build.sh installs them (web/tools.sh).

# 3. Chromium from Debian (never `playwright install`, which downloads its own browsers).
if ! command -v chromium >/dev/null; then
  step "installing chromium from apt"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
  $SUDO apt-get update
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y chromium
fi

# 4. The e2e test's npm packages (playwright-core, pngjs), exactly as locked.
if ! (cd web && npm ls --all >/dev/null 2>&1); then
  step "npm ci"
  (cd web && npm ci --no-audit --no-fund)
fi

# 5. Build the page (unless BEAMRIDE_DIST names one built already: check.sh builds it beside
#    the native tests) and the native CLI the test compares with.
if [ -n "${BEAMRIDE_DIST:-}" ] && [ -f "$BEAMRIDE_DIST/index.html" ]; then
  step "the page built already: $BEAMRIDE_DIST"
else
  step "building the page"
  bash web/build.sh
fi
# The binary `cargo test` built for the CLI tests: `cargo build` would build it again with the
# normal build's features (the test build unifies the dev-dependencies' features in), relinking
# winit, egui and more. After `cargo test` this is a no-op.
step "the native CLI (as the tests built it)"
cargo test --no-run --test cli

# 6. The browser test.
step "browser end-to-end test"
BEAMRIDE_BIN="$TARGET_DIR/debug/beamride" node web/e2e.mjs
