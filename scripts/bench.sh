#!/usr/bin/env bash
# Instructions per step of the native loop (callgrind: the same figure on any load), and ns per
# environment step, native and wasm (Node), for the paper's 3x3 and 4x4 at s = 0.1 (and
# natively at s = 0), the page's Lab against wasm run after run at the page's 1000 runs, and the
# whole paper sweep's wall time (both presets) on 1 and on 2 threads, with their ratio. Best of 3
# wall times; on a loaded machine compare builds in alternation. Usage: scripts/bench.sh [--json]
# Statistical criterion benchmarks: `cargo bench --bench steps`.
source "$(dirname "$0")/lib/tools.sh"
cd "$ROOT"
json=0
[ "${1:-}" = "--json" ] && json=1
cargo build --release -p qsd >&2
qsd="$ROOT/target/release/qsd"
runs=10000

# Best-of-3 wall time of a command, in seconds.
best_seconds() {
  local best="" t0 t1 s
  for _ in 1 2 3; do
    t0=$(date +%s%N); "$@" >/dev/null; t1=$(date +%s%N)
    s=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.6f", (b - a) / 1e9 }')
    if [ -z "$best" ] || awk -v s="$s" -v b="$best" 'BEGIN { exit !(s < b) }'; then best="$s"; fi
  done
  echo "$best"
}

native_ns() {
  local preset="$1" scale="$2" steps secs
  steps=$("$qsd" train --preset "$preset" --scale "$scale" --runs $runs --threads 1 --format json | awk -F'[:,]' '/"total_steps"/ { print $2; exit }')
  secs=$(best_seconds "$qsd" train --preset "$preset" --scale "$scale" --runs $runs --threads 1 --format json)
  awk -v s="$secs" -v n="$steps" 'BEGIN { printf "%.2f", s * 1e9 / n }'
}

# Instructions per step under callgrind (valgrind), which counts instructions, not seconds: the
# same figure whatever else the machine is doing (its wall times move by up to half here). The
# marginal count, from 2000 runs against 1000, leaves out the fixed costs (start-up, the shortest
# tour, the report). Empty when valgrind is missing.
instructions() {
  local preset="$1" scale="$2" runs i1 i2 s1 s2
  command -v valgrind >/dev/null || { echo ""; return; }
  for runs in 1000 2000; do
    i2=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$qsd" train --preset "$preset" --scale "$scale" \
      --runs $runs --threads 1 --format json 2>&1 >/dev/null | awk '/Collected/ { print $NF }')
    s2=$("$qsd" train --preset "$preset" --scale "$scale" --runs $runs --threads 1 --format json | awk -F'[:,]' '/"total_steps"/ { print $2; exit }')
    [ $runs = 1000 ] && { i1=$i2; s1=$s2; }
  done
  awk -v a="$i1" -v b="$i2" -v s="$s1" -v t="$s2" 'BEGIN { printf "%.1f", (b - a) / (t - s) }'
}
i3=$(instructions paper-3x3 0.1)
i4=$(instructions paper-4x4 0.1)
n3=$(native_ns paper-3x3 0.1)
n4=$(native_ns paper-4x4 0.1)
z3=$(native_ns paper-3x3 0)
z4=$(native_ns paper-4x4 0)
# The whole paper sweep: both presets, every paper s, 1000 runs x 100 episodes each.
paper_sweep() {
  "$qsd" sweep --preset paper-3x3 --format json --threads "$1"
  "$qsd" sweep --preset paper-4x4 --format json --threads "$1"
}
sweep1=$(best_seconds paper_sweep 1)
sweep2=$(best_seconds paper_sweep 2)
ratio=$(awk -v a="$sweep1" -v b="$sweep2" 'BEGIN { printf "%.3f", b / a }')
sweep1=$(awk -v s="$sweep1" 'BEGIN { printf "%.3f", s }')
sweep2=$(awk -v s="$sweep2" 'BEGIN { printf "%.3f", s }')
build_wasm >&2
w3=$(node scripts/bench-wasm.mjs paper-3x3 10000)
w4=$(node scripts/bench-wasm.mjs paper-4x4 10000)
l3=$(node scripts/bench-wasm.mjs paper-3x3 1000 lab)
l4=$(node scripts/bench-wasm.mjs paper-4x4 1000 lab)
# Run after run at the Lab's 1000 runs: the same fixed costs (the optimum's solve, the report).
k3=$(node scripts/bench-wasm.mjs paper-3x3 1000)
k4=$(node scripts/bench-wasm.mjs paper-4x4 1000)
r() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
if [ "$json" = 1 ]; then
  printf '{"instructions_per_step": {"3x3": %s, "4x4": %s}, "native": {"3x3": %s, "4x4": %s}, "native_s0": {"3x3": %s, "4x4": %s}, "wasm": {"3x3": %s, "4x4": %s}, "wasm_lab": {"3x3": %s, "4x4": %s}, "wasm_1000": {"3x3": %s, "4x4": %s}, "paper_sweep_seconds": {"threads_1": %s, "threads_2": %s}}\n' \
    "${i3:-null}" "${i4:-null}" "$n3" "$n4" "$z3" "$z4" "$w3" "$w4" "$l3" "$l4" "$k3" "$k4" "$sweep1" "$sweep2"
else
  printf 'instructions per step (callgrind, native, s = 0.1; the same on any load)\n  3x3 %s   4x4 %s\nns per step (best of 3, native on one thread)\n  native s = 0.1  3x3 %s   4x4 %s\n  native s = 0    3x3 %s   4x4 %s\n  wasm            3x3 %s   4x4 %s   (s = 0.1, Node, run after run as native; %sx, %sx native)\n  wasm Lab        3x3 %s   4x4 %s   (the page: 1000 runs side by side, the worker'"'"'s 16 ms slices;\n                                      %sx, %sx run after run at 1000 runs: %s, %s)\nwhole paper sweep (both grids, 1000 runs x 100 episodes per s)\n  1 thread   %s s\n  2 threads  %s s   (ratio %s)\n' \
    "${i3:-n/a}" "${i4:-n/a}" "$n3" "$n4" "$z3" "$z4" "$w3" "$w4" "$(r "$w3" "$n3")" "$(r "$w4" "$n4")" "$l3" "$l4" "$(r "$l3" "$k3")" "$(r "$l4" "$k4")" "$k3" "$k4" "$sweep1" "$sweep2" "$ratio"
fi
