#!/usr/bin/env python3
"""Plots the planner benchmarks (Google Benchmark JSON) as the curves of
docs/PERFORMANCE.md: time against N, grid side and BS count, per method.

    build/bench/stwo_bench --benchmark_filter='BM_DefaultScenario|BM_GridSize|BM_BaseStations' \\
        --benchmark_out=bench.json --benchmark_out_format=json
    tools/plot_bench.py bench.json docs/perf.svg
"""
import json
import re
import sys

NAMES = {0: "Vanilla A*", 1: "Signal-Aware A*", 2: "Optical-only A*", 3: "STWO"}
COLOURS = {0: "#1f77b4", 1: "#ff7f0e", 2: "#2ca02c", 3: "#d62728"}
PANELS = [("BM_DefaultScenario", "uavs", "UAVs (default scenario)"),
          ("BM_GridSize", "side", "grid side, nodes (100 UAVs)"),
          ("BM_BaseStations", "bs", "base stations (100 x 100, 100 UAVs)")]


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    with open(argv[1]) as f:
        runs = json.load(f)["benchmarks"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, (family, arg, xlabel) in zip(axes, PANELS):
        by_method = {}
        for r in runs:
            m = re.fullmatch(family + r"/method:(\d)/" + arg + r":(\d+)", r["name"])
            if m:
                ms = r["real_time"] * {"ms": 1, "us": 1e-3, "ns": 1e-6, "s": 1e3}[r["time_unit"]]
                by_method.setdefault(int(m.group(1)), []).append((int(m.group(2)), ms))
        for method, pts in sorted(by_method.items()):
            pts.sort()
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", ms=4,
                    color=COLOURS[method], label=NAMES[method])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("wall time per plan (ms)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("stwo planners, one thread (exact; STWO/Optical-only with cost-to-go tables)", fontsize=10)
    fig.tight_layout()
    fig.savefig(argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
