#!/usr/bin/env bash
# Builds the wasm core into web/pkg (installing what is missing) and serves web/ on
# http://127.0.0.1:PORT (default 8080). Usage: scripts/serve.sh [--port N] [--no-serve]
source "$(dirname "$0")/lib/tools.sh"
port="${PORT:-8080}"
serve=1
while [ $# -gt 0 ]; do
  case "$1" in
    --port) port="${2:?--port needs a number}"; shift 2 ;;
    --port=*) port="${1#--port=}"; shift ;;
    --no-serve) serve=0; shift ;;
    -h|--help) sed -n 2,3p "$0"; exit 0 ;;
    *) echo "serve.sh: unknown option $1 (allowed: --port N, --no-serve)" >&2; exit 2 ;;
  esac
done
case "$port" in ''|*[!0-9]*) echo "serve.sh: port: must be a number 1-65535, got $port" >&2; exit 2 ;; esac
build_wasm
[ "$serve" = 1 ] || exit 0
say "serving $ROOT/web at http://127.0.0.1:$port/  (Ctrl-C to stop)"
echo "http://127.0.0.1:$port/"
exec python3 -m http.server "$port" --bind 127.0.0.1 --directory "$ROOT/web"
