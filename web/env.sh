#!/usr/bin/env bash
# Sourced first by the web scripts: moves to the repository root and makes CARGO_TARGET_DIR
# (default target/) absolute, as ROOT and TARGET_DIR, so node and cargo agree on where the
# page and the native binary are.
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT="$PWD"
TARGET_DIR="${CARGO_TARGET_DIR:-target}"
case "$TARGET_DIR" in /*) ;; *) TARGET_DIR="$ROOT/$TARGET_DIR" ;; esac
export CARGO_TARGET_DIR="$TARGET_DIR"
export PATH="$HOME/.cargo/bin:$PATH"
