#!/usr/bin/env bash
# Builds the wasm core into web/pkg/ (installing the target, wasm-bindgen-cli and npm tools if missing).
source "$(dirname "$0")/lib/tools.sh"
build_wasm
