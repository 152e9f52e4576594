#!/usr/bin/env python3
"""Search the parameters the paper omits (alpha, gamma, epsilon, the step limit) for presets that
reproduce its published tables.

Usage:
  scripts/calibrate.py paper   [3x3|4x4] [--runs N]   Tables III/IV only (success), the paper-* presets
  scripts/calibrate.py replica [3x3|4x4] [--runs N]   Tables III-VI jointly, the replica-* presets

Needs target/release/qsd (cargo build --release). Prints every candidate's score, best last.

* `paper` scores the RMS error of the maximum success rate in percentage points over the paper's
  s values, under the paper-* reading (success = terminated, the first move free, Euclidean cells).
* `replica` fixes the reading of the replica-* presets (success = clean, the arm starting over
  G1, Algorithm 2 as printed) and scores success, total distance and minimum distance together:
  each RMS divided by its bar (the issue's: 3x3 2.5 points / 1.5 / 1.5 cells, 4x4 5 / 3.5 / 2.5),
  the worst of the three first (<= 1 meets every bar), and whether the total distance dips and
  then rises with s (Table V's shape) as a tie-break.

The paper's values come from the core (crate/src/study/paper.rs), as each sweep result's `paper` row.
"""
import itertools, json, subprocess, sys
from pathlib import Path

QSD = Path(__file__).resolve().parent.parent / "target" / "release" / "qsd"

PAPER_GRID = {
    "3x3": dict(alpha=[0.1, 0.3, 0.5], gamma=[0.8, 0.9, 0.95], epsilon=[0.1, 0.12, 0.14, 0.15, 0.16, 0.18], max_steps=[10, 11, 12]),
    "4x4": dict(alpha=[0.1, 0.3, 0.5], gamma=[0.8, 0.9, 0.95], epsilon=[0.08, 0.09, 0.1, 0.11, 0.12], max_steps=[12, 13, 14, 15]),
}
REPLICA_GRID = {
    "3x3": dict(alpha=[0.2, 0.225, 0.25, 0.275, 0.3, 0.35], gamma=[0.85, 0.9, 0.95],
                epsilon=[0.11, 0.12, 0.13, 0.14, 0.15], max_steps=[20, 25, 30, 40]),
    "4x4": dict(alpha=[0.2, 0.25, 0.275, 0.3, 0.35], gamma=[0.85, 0.9, 0.95],
                epsilon=[0.08, 0.1, 0.12, 0.14], max_steps=[20, 30, 40, 60]),
}
REPLICA_READING = ["--success", "clean", "--start", "0", "--distance", "paper-literal"]
# The bars: RMS of success (points), total distance and minimum distance (cells).
BARS = {"3x3": (2.5, 1.5, 1.5), "4x4": (5.0, 3.5, 2.5)}


def sweep(grid, runs, seed, params, reading):
    args = [str(QSD), "sweep", "--preset", f"paper-{grid}", "--runs", str(runs), "--seed", str(seed),
            "--format", "json", *reading]
    for k, v in params.items():
        args += [f"--{k.replace('_', '-')}", str(v)]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout
    return json.loads(out)["results"]


def rms(results, pick):
    pairs = [(pick(r["table"]), pick(r["paper"])) for r in results]
    return (sum((a - b) ** 2 for a, b in pairs) / len(pairs)) ** 0.5


def dips_then_rises(values):
    low = min(range(len(values)), key=values.__getitem__)
    return 0 < low < len(values) - 1 and values[-1] > values[low]


def replica_score(grid, results):
    """(worst RMS / bar, sum of the ratios, the three RMS, dips-then-rises)."""
    got = (rms(results, lambda t: t["max_success_rate"] * 100),
           rms(results, lambda t: t["total_distance"]),
           rms(results, lambda t: t["min_distance"]))
    ratios = [g / b for g, b in zip(got, BARS[grid])]
    shape = dips_then_rises([r["table"]["total_distance"] for r in results])
    return max(ratios) + (0 if shape else 1), sum(ratios), got, shape


def main():
    args = [a for a in sys.argv[1:]]
    runs = int(args[args.index("--runs") + 1]) if "--runs" in args else 1000
    seed = int(args[args.index("--seed") + 1]) if "--seed" in args else 1
    words = [a for a in args if not a.startswith("-") and not a.isdigit()]
    mode = words[0] if words else "paper"
    grid = words[1] if len(words) > 1 else "3x3"
    space = (PAPER_GRID if mode == "paper" else REPLICA_GRID)[grid]
    names = list(space)
    results = []
    for values in itertools.product(*space.values()):
        params = dict(zip(names, values))
        if mode == "paper":
            res = sweep(grid, runs, seed, params, [])
            score = rms(res, lambda t: t["max_success_rate"] * 100)
            line = f"{score:6.2f}  {params}  {[round(r['table']['max_success_rate'] * 100, 1) for r in res]}"
            results.append((score, line))
        else:
            res = sweep(grid, runs, seed, params, REPLICA_READING)
            worst, total, got, shape = replica_score(grid, res)
            line = (f"{worst:6.3f} {total:6.3f}  success {got[0]:5.2f}  total {got[1]:5.2f}  "
                    f"min {got[2]:5.2f}  dip-rise {'yes' if shape else 'no '}  {params}")
            results.append(((worst, total), line))
    for _, line in sorted(results, key=lambda r: r[0], reverse=True):
        print(line)


if __name__ == "__main__":
    main()
