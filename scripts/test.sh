#!/usr/bin/env bash
# Runs every test: formatting, clippy (native and wasm), the native tests, the wasm tests under
# Node (against native output produced in this same run) and the browser tests in headless
# Chromium. Installs whatever is missing first. `.ci/run` calls exactly this.
source "$(dirname "$0")/lib/tools.sh"
cd "$ROOT"

ensure_wasm_target
ensure_wasm_bindgen
ensure_node_modules
ensure_chromium

say "cargo fmt --check"
cargo fmt --all -- --check
say "clippy (native, all targets)"
cargo clippy --all-targets -- -D warnings
say "clippy (wasm32 library and tests)"
cargo clippy -p qsd --lib --tests --target wasm32-unknown-unknown --no-default-features -- -D warnings

say "native tests"
cargo build --release -p qsd
cargo test -p qsd

say "native reference for the wasm tests"
ref="$ROOT/target/native-reference"
mkdir -p "$ref"
qsd="$ROOT/target/release/qsd"
"$qsd" train --preset paper-3x3 --scale 0.1 --runs 50 --seed 7 --format json >"$ref/train-3x3.json"
"$qsd" train --preset paper-4x4 --scale 0.1 --runs 50 --seed 7 --format json >"$ref/train-4x4.json"
"$qsd" train --preset paper-3x3 --scale 0.1 --runs 50 --seed 7 --algorithm aware --format json >"$ref/train-3x3-aware.json"
"$qsd" train --preset paper-3x3 --scale 0.1 --runs 50 --seed 7 --algorithm expected-sarsa --format json >"$ref/train-3x3-expected-sarsa.json"
"$qsd" sweep --preset paper-3x3 --scale 0.1 --runs 50 --seed 7 --scales 0,0.1,0.2 --format json >"$ref/sweep-3x3.json"
"$qsd" train --preset paper-3x3 --scale 0.1 --runs 50 --seed 7 --format csv >"$ref/train-3x3.csv" # the page's exports
"$qsd" sweep --preset paper-3x3 --scale 0.1 --runs 50 --seed 7 --scales 0,0.1,0.2 --format tables-csv >"$ref/sweep-3x3-tables.csv"
"$qsd" train --preset paper-3x3 --scale 0 --runs 50 --seed 7 --format json >"$ref/train-3x3-s0.json"
"$qsd" effect "$ref/train-3x3-s0.json" "$ref/train-3x3.json" --format json >"$ref/effect-3x3.json" # B: s = 0.1
"$qsd" train --preset replica-3x3 --scale 0.1 --runs 50 --seed 7 --format json >"$ref/train-replica-3x3.json"
"$qsd" train --preset paper-3x3 --scale 0.1 --runs 50 --seed 7 --start stay --success clean --format json >"$ref/train-3x3-stay.json"
for a in q qsd sarsa expected-sarsa shaped aware; do # the inspector's Q-table file of run 7
  "$qsd" train --preset paper-3x3 --scale 0.1 --runs 50 --seed 7 --algorithm "$a" --save-q "$ref/q-3x3-$a-run7.json" --run 7 --format json >/dev/null
done
# Learning spreads: run 7's table after 40 episodes (the scrubber's episode 40 of 100)
"$qsd" train --preset paper-3x3 --scale 0.1 --runs 50 --seed 7 --episodes 40 --save-q "$ref/q-3x3-qsd-run7-episode40.json" --run 7 --format json >/dev/null
for d in metres joint time; do # costs through crate::math (libm): the same bits on both targets
  "$qsd" train --preset paper-3x3 --scale 0.1 --runs 50 --seed 7 --distance "$d" --format json >"$ref/train-3x3-$d.json"
  "$qsd" optimum --preset paper-3x3 --distance "$d" --format json >"$ref/optimum-3x3-$d.json"
  "$qsd" optimum --preset paper-4x4 --distance "$d" --format json >"$ref/optimum-4x4-$d.json"
done

say "wasm tests under Node (wasm-bindgen-test)"
cargo test -p qsd --target wasm32-unknown-unknown --no-default-features --test web

say "browser tests (headless Chromium)"
build_wasm
QSD_BIN="$qsd" node --test tests/browser/
node --test tests/unit/

say "all tests passed"
