#!/usr/bin/env python3
"""Search alpha, gamma, epsilon and max-steps for the presets that best reproduce the paper's
Tables III/IV (maximum success rate per scale factor). The paper omits these parameters.

Usage: scripts/calibrate.py [3x3|4x4] [--runs N]   (needs target/release/qsd: cargo build --release)
Prints every candidate's score (RMS error in percentage points over the paper's s values), best last.
The paper's values come from the core (crate/src/paper.rs), as each sweep result's `paper` row.
"""
import itertools, json, subprocess, sys
from pathlib import Path

QSD = Path(__file__).resolve().parent.parent / "target" / "release" / "qsd"
GRID = {
    "3x3": dict(alpha=[0.1, 0.3, 0.5], gamma=[0.8, 0.9, 0.95], epsilon=[0.1, 0.12, 0.14, 0.15, 0.16, 0.18], max_steps=[10, 11, 12]),
    "4x4": dict(alpha=[0.1, 0.3, 0.5], gamma=[0.8, 0.9, 0.95], epsilon=[0.08, 0.09, 0.1, 0.11, 0.12], max_steps=[12, 13, 14, 15]),
}

def score(grid, runs, alpha, gamma, epsilon, max_steps):
    # No --scales: the preset's sweep is the paper's list, and every result carries its row.
    out = subprocess.run([str(QSD), "sweep", "--preset", f"paper-{grid}", "--runs", str(runs),
                          "--alpha", str(alpha), "--gamma", str(gamma), "--epsilon", str(epsilon),
                          "--max-steps", str(max_steps), "--format", "json"],
                         check=True, capture_output=True, text=True).stdout
    results = json.loads(out)["results"]
    got = [r["table"]["max_success_rate"] * 100 for r in results]
    want = [r["paper"]["max_success_rate"] * 100 for r in results]
    return (sum((g - w) ** 2 for g, w in zip(got, want)) / len(want)) ** 0.5, got

def main():
    grid = sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith("-") else "3x3"
    runs = int(sys.argv[sys.argv.index("--runs") + 1]) if "--runs" in sys.argv else 300
    g = GRID[grid]
    results = []
    for a, gm, e, m in itertools.product(g["alpha"], g["gamma"], g["epsilon"], g["max_steps"]):
        rms, got = score(grid, runs, a, gm, e, m)
        results.append((rms, dict(alpha=a, gamma=gm, epsilon=e, max_steps=m), got))
    for rms, params, got in sorted(results, key=lambda r: -r[0]):
        print(f"{rms:6.2f}  {params}  {[round(x, 1) for x in got]}")

if __name__ == "__main__":
    main()
