#!/usr/bin/env bash
# Builds the web page into $CARGO_TARGET_DIR/web/dist (default target/web/dist): the release
# wasm of the library, wasm-bindgen's JS glue, index.html and assets/. Needs the
# wasm32-unknown-unknown target and wasm-bindgen-cli at the Cargo.lock version, which
# web/tools.sh installs when missing. An optional wasm-opt pass (Debian's binaryen) runs when WASM_OPT=1.
set -euo pipefail
# shellcheck source=web/env.sh
source "$(dirname "$0")/env.sh"
OUT="$TARGET_DIR/web/dist"
# shellcheck source=web/tools.sh
source "$ROOT/web/tools.sh"

cargo build --lib --release --target wasm32-unknown-unknown
WASM="$TARGET_DIR/wasm32-unknown-unknown/release/beamride.wasm"

rm -rf "$OUT"
mkdir -p "$OUT/pkg"
wasm-bindgen --target web --no-typescript --out-dir "$OUT/pkg" "$WASM"
if [ "${WASM_OPT:-0}" = 1 ] && command -v wasm-opt >/dev/null; then
  # Binaryen's feature flags for what rustc emits by default for wasm32.
  if wasm-opt -O2 --enable-bulk-memory --enable-sign-ext --enable-mutable-globals \
      --enable-nontrapping-float-to-int --enable-reference-types --enable-multivalue \
      "$OUT/pkg/beamride_bg.wasm" -o "$OUT/pkg/beamride_bg.opt.wasm"; then
    mv "$OUT/pkg/beamride_bg.opt.wasm" "$OUT/pkg/beamride_bg.wasm"
  else
    echo "wasm-opt failed; keeping the unoptimised wasm" >&2
    rm -f "$OUT/pkg/beamride_bg.opt.wasm"
  fi
fi
cp "$ROOT/index.html" "$OUT/"
cp -r "$ROOT/assets" "$OUT/"
SIZE=$(stat -c %s "$OUT/pkg/beamride_bg.wasm")
echo "built $OUT (beamride_bg.wasm: $SIZE bytes, $((SIZE / 1024)) KiB)"
