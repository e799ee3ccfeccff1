#!/usr/bin/env bash
# Installs what building the page needs, each only when missing: the wasm32 target and
# wasm-bindgen-cli at exactly the version of the wasm-bindgen crate in Cargo.lock (from
# crates.io; a tool that downloads its own binaries would fail on these machines).
# Sourced by web/build.sh, after web/env.sh.

# 1. The wasm target.
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  echo "== web/tools.sh: adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

# 2. wasm-bindgen-cli at the version of the wasm-bindgen crate in Cargo.lock (the CLI refuses a
#    mismatched crate). Without --locked: its own lock file names a crate the registry may lack.
WBG_VERSION=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
if [ -z "$WBG_VERSION" ]; then echo "no wasm-bindgen in Cargo.lock" >&2; exit 1; fi
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$WBG_VERSION" ]; then
  echo "== web/tools.sh: installing wasm-bindgen-cli $WBG_VERSION (a few minutes, once)"
  cargo install wasm-bindgen-cli --version "=$WBG_VERSION"
fi


# 3. wasm-opt from Debian's binaryen (the page is shipped optimised; WASM_OPT=0 skips it).
if [ "${WASM_OPT:-1}" = 1 ] && ! command -v wasm-opt >/dev/null; then
  echo "== web/tools.sh: installing binaryen (wasm-opt) from apt"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
  if ! { $SUDO apt-get update && $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y binaryen; }; then
    echo "== web/tools.sh: binaryen could not be installed; the page is built unoptimised" >&2
  fi
fi
