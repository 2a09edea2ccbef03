#!/usr/bin/env bash
# Builds the page (scripts/build-web.sh) and serves the [dist] dir of wasm-pack.toml
# at http://127.0.0.1:${PORT:-8080}/ until Ctrl-C. Python 3.11's http.server sends
# .wasm as application/wasm, which WebAssembly.compileStreaming needs.
#   PORT=9000 scripts/serve.sh        another port
#   scripts/serve.sh --no-build       serve what is already built
set -euo pipefail
cd "$(dirname "$0")/.."

build=1
for arg in "$@"; do
  case "$arg" in
    --no-build) build=0 ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) echo "serve: unknown flag $arg (try --help)" >&2; exit 2 ;;
  esac
done
port="${PORT:-8080}"

if (( build )); then bash scripts/build-web.sh; fi
eval "$(python3 scripts/webcfg.py shell)"
[[ -d "$CFG_DIST_DIR" ]] || { echo "serve: no $CFG_DIST_DIR/: run without --no-build" >&2; exit 1; }

echo "serve: http://127.0.0.1:$port/ (served page: index.html; single file: ${CFG_SINGLE_FILE#"$CFG_DIST_DIR"/})"
exec python3 -m http.server --bind 127.0.0.1 "$port" --directory "$CFG_DIST_DIR"
