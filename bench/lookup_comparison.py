#!/usr/bin/env python3
"""Issue 13's lookup table, measured side by side in one run.

    bench/lookup_comparison.py [--rounds N] [--min-time S] [--bench PATH]

Alternates build/release/bench/arc_length_bench (exact, exact without the direct interpolant,
the paper's table, the three.js-style C++ port) and bench/three_js/lookup_bench.mjs (three.js
itself under Node.js) N times on one core (taskset -c 1 when available), then prints the CPU
nanoseconds per lookup (min and median over the rounds) and the throughput ratios exact / other.
The two programs alternate so that a busy host slows them alike. Needs `npm ci` in
bench/three_js (scripts/dev does it).
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = [
    ("SBezier", "random", "S-shaped Bezier, random s"),
    ("SBezier", "sequential", "same, sequential s"),
    ("UniformCatmullRom6", "random", "uniform Catmull-Rom through 6 points, random s"),
    ("UniformCatmullRom6", "sequential", "same, sequential s"),
]
KINDS = ["Exact", "ExactPolished", "Table", "ThreeJs", "ThreeJsLibrary"]


def pinned(command):
    return (["taskset", "-c", "1"] if shutil.which("taskset") else []) + command


def run_cpp(bench, min_time):
    out = subprocess.run(
        pinned([bench, "--benchmark_filter=SBezier|UniformCatmullRom6",
                f"--benchmark_min_time={min_time}", "--benchmark_format=json"]),
        check=True, capture_output=True, text=True).stdout
    return {b["name"]: b["cpu_time"] for b in json.loads(out)["benchmarks"]}


def run_node(min_time):
    script = os.path.join(ROOT, "bench", "three_js", "lookup_bench.mjs")
    out = subprocess.run(pinned(["node", script, "--min-time", str(min_time), "--json"]),
                         check=True, capture_output=True, text=True).stdout
    return {b["name"]: b["cpu_ns"] for b in json.loads(out)["benchmarks"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--min-time", type=float, default=0.3)
    parser.add_argument("--bench", default=os.path.join(ROOT, "build", "release", "bench",
                                                        "arc_length_bench"))
    args = parser.parse_args()
    samples = {}
    for _ in range(args.rounds):
        for results in (run_cpp(args.bench, args.min_time), run_node(args.min_time)):
            for name, ns in results.items():
                samples.setdefault(name, []).append(ns)

    def stat(curve, requests, kind, pick):
        values = samples.get(f"BM_{curve}_{requests}_{kind}")
        if not values:
            sys.exit(f"lookup_comparison: no figures for BM_{curve}_{requests}_{kind}")
        return pick(values)

    print(f"{args.rounds} rounds, min / median CPU ns per lookup + point; ratios are throughput "
          "exact / other from the medians")
    print("| case | exact | exact, no direct interpolant | table du = 0.05 | three.js-style C++ "
          "| three.js | exact / three.js | exact / table | exact / three.js-style |")
    print("|---|---|---|---|---|---|---|---|---|")
    for curve, requests, label in CASES:
        cells = [f"{stat(curve, requests, k, min):.1f} / {stat(curve, requests, k, statistics.median):.1f}"
                 for k in KINDS]
        exact = stat(curve, requests, "Exact", statistics.median)
        ratios = [stat(curve, requests, k, statistics.median) / exact
                  for k in ("ThreeJsLibrary", "Table", "ThreeJs")]
        print(f"| {label} | " + " | ".join(cells) + " | " +
              " | ".join(f"{r:.2f}x" for r in ratios) + " |")


if __name__ == "__main__":
    main()
