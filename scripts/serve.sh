#!/usr/bin/env bash
# Builds the wasm core into web/pkg (installing what is missing) and serves web/ on
# http://127.0.0.1:PORT (default 8080). Usage: scripts/serve.sh [--port N] [--no-serve] [--bundle DIR]
# --bundle DIR writes a self-contained copy of the page into DIR (for any static server or a USB stick) and exits.
source "$(dirname "$0")/lib/tools.sh"
port="${PORT:-8080}"
serve=1
bundle=""
while [ $# -gt 0 ]; do
  case "$1" in
    --port) port="${2:?--port needs a number}"; shift 2 ;;
    --port=*) port="${1#--port=}"; shift ;;
    --no-serve) serve=0; shift ;;
    --bundle) bundle="${2:?--bundle needs a directory}"; shift 2 ;;
    --bundle=*) bundle="${1#--bundle=}"; shift ;;
    -h|--help) sed -n 2,4p "$0"; exit 0 ;;
    *) echo "serve.sh: unknown option $1 (allowed: --port N, --no-serve, --bundle DIR)" >&2; exit 2 ;;
  esac
done
case "$port" in ''|*[!0-9]*) echo "serve.sh: port: must be a number 1-65535, got $port" >&2; exit 2 ;; esac
build_wasm
if [ -n "$bundle" ]; then
  if [ -e "$bundle" ] && [ -n "$(ls -A "$bundle" 2>/dev/null)" ] && [ ! -f "$bundle/sw.js" ]; then
    echo "serve.sh: bundle: $bundle is not empty and not an earlier bundle; give a new or empty directory" >&2
    exit 2
  fi
  mkdir -p "$bundle"
  cp -R "$ROOT/web/." "$bundle/"
  say "wrote the lab to $bundle: serve it with any static server (e.g. python3 -m http.server -d $bundle); it works offline after the first visit"
  exit 0
fi
[ "$serve" = 1 ] || exit 0
say "serving $ROOT/web at http://127.0.0.1:$port/  (Ctrl-C to stop)"
echo "http://127.0.0.1:$port/"
exec python3 -m http.server "$port" --bind 127.0.0.1 --directory "$ROOT/web"
