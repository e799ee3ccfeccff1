#!/usr/bin/env bash
# Builds the page and serves it on http://127.0.0.1:PORT/ (default 8080); prints the address.
set -euo pipefail
# shellcheck source=web/env.sh
source "$(dirname "$0")/env.sh"
PORT="${1:-${PORT:-8080}}"
bash web/build.sh
exec node web/server.mjs "$TARGET_DIR/web/dist" "$PORT"
