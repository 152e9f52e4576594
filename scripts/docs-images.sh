#!/usr/bin/env bash
# Makes the README's pictures again (docs/page.png, docs/reproduction.svg) from the page and the
# CLI; tests/browser/docs-images.test.mjs checks they are current. Builds what it needs first.
source "$(dirname "$0")/lib/tools.sh"
cd "$ROOT"
ensure_node_modules
ensure_chromium
build_wasm
cargo build --release -p qsd >&2
QSD_BIN="$ROOT/target/release/qsd" node tests/browser/readme-images.mjs --out "$ROOT/docs"
