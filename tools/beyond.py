#!/usr/bin/env python3
"""The beyond-the-paper evaluation: the methods and cost variants against the PeakLoad bound.

For each case (the default scenario at N = 120/200/240, and a generated "continuous
operations" family: 4 goals, departures over 150 steps) and seed, runs

    stwo compare --methods vanilla,signal,stwo,nc --bound --format json
    stwo compare --methods nc --nc-replan all         (STWO-NC all)
    stwo compare --methods stwo --own-traffic         (STWO+own)
    stwo compare --methods stwo --handover-cost 50    (STWO+H50)
    stwo compare --methods stwo --handover-cost 200   (STWO+H200)

and writes one CSV row per (case, seed, variant), a Markdown table of the means, and a plot
of the handover/peak trade-off. Every number comes from the CLI a user runs.

    /usr/bin/python3 tools/beyond.py --stwo build/stwo --seeds 10 --out docs/beyond.csv \
        --table docs/beyond-table.md --plot docs/beyond-handover.svg
"""
import argparse, csv, json, os, statistics, subprocess, sys, tempfile

CONTINUOUS = ["--bs", "10", "--aggs", "3", "--uavs", "200", "--goals", "4", "--departure-window", "150",
              "--bs-agg-gbps", "10", "--agg-core-gbps", "40", "--rsrp-min-dbm", "-100"]
VARIANTS = [  # (label, methods, extra options)
    (None, "vanilla,signal,stwo,nc", []),
    ("STWO-NC all", "nc", ["--nc-replan", "all"]),
    ("STWO+own", "stwo", ["--own-traffic"]),
    ("STWO+H50", "stwo", ["--handover-cost", "50"]),
    ("STWO+H200", "stwo", ["--handover-cost", "200"]),
]
LABELS = {"vanilla": "Vanilla A*", "signal": "Signal-Aware A*", "stwo": "STWO", "nc": "STWO-NC"}
FIELDS = ["case", "seed", "variant", "bound", "peak_load", "gap", "congestion_ratio", "avg_length_m",
          "makespan", "handovers", "avg_rsrp_dbm", "wall_ms"]


def compare(stwo, scenario_args, methods, extra):
    cmd = [stwo, "compare", *scenario_args, "--methods", methods, "--bound", "--format", "json", *extra]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"beyond.py: {' '.join(cmd)} failed: {done.stderr.strip()}")
    return json.loads(done.stdout)


def rows_for(stwo, case, seed, scenario_args):
    rows = []
    for label, methods, extra in VARIANTS:
        j = compare(stwo, scenario_args, methods, extra)
        bound = j["bound"]["peak_load_lower_bound"]
        for r in j["results"]:
            m = r["metrics"]
            rows.append({"case": case, "seed": seed, "variant": label or LABELS[r["method"]], "bound": bound,
                         "peak_load": m["peak_load"], "gap": r["gap_to_bound"],
                         "congestion_ratio": m["congestion_ratio"], "avg_length_m": m["avg_length_m"],
                         "makespan": m["makespan"], "handovers": m["handovers"],
                         "avg_rsrp_dbm": m["avg_rsrp_dbm"], "wall_ms": r["stats"]["wall_ms"]})
    return rows


def markdown(rows):
    cases = list(dict.fromkeys(r["case"] for r in rows))
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    out = ["| case (seeds) | method | bound % | PeakLoad % | gap (pt) | Cong % | AvgLen m | makespan | handovers "
           "| AvgRSRP dBm | time ms |", "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for case in cases:
        for v in variants:
            sel = [r for r in rows if r["case"] == case and r["variant"] == v]
            if not sel:
                continue
            mean = lambda k: statistics.fmean(float(r[k]) for r in sel)
            out.append(f"| {case} ({len(sel)}) | {v} | {100 * mean('bound'):.2f} | {100 * mean('peak_load'):.2f} | "
                       f"{100 * mean('gap'):.2f} | {100 * mean('congestion_ratio'):.2f} | {mean('avg_length_m'):.1f} | "
                       f"{mean('makespan'):.1f} | {mean('handovers'):.0f} | {mean('avg_rsrp_dbm'):.2f} | "
                       f"{mean('wall_ms'):.0f} |")
    return "\n".join(out) + "\n"


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    cases = [c for c in dict.fromkeys(r["case"] for r in rows)]
    fig, axes = plt.subplots(1, len(cases), figsize=(4.2 * len(cases), 3.6), squeeze=False)
    for ax, case in zip(axes[0], cases):
        for v, marker in [("STWO", "o"), ("STWO+H50", "s"), ("STWO+H200", "^"), ("STWO-NC", "D"), ("STWO-NC all", "P"),
                          ("STWO+own", "v")]:
            sel = [r for r in rows if r["case"] == case and r["variant"] == v]
            if sel:
                ax.scatter([float(r["handovers"]) for r in sel], [100 * float(r["peak_load"]) for r in sel],
                           marker=marker, label=v, alpha=0.75)
        bounds = [100 * float(r["bound"]) for r in rows if r["case"] == case]
        ax.axhline(statistics.fmean(bounds), color="grey", linestyle="--", linewidth=1, label="bound (mean)")
        ax.set_title(case, fontsize=9)
        ax.set_xlabel("handovers (all UAVs)")
        ax.set_ylabel("PeakLoad (%)")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stwo", default="build/stwo")
    ap.add_argument("--seeds", type=int, default=10, help="seeds per default-scenario case")
    ap.add_argument("--continuous-seeds", type=int, default=12)
    ap.add_argument("--uavs", default="120,200,240", help="default-scenario UAV counts")
    ap.add_argument("--out", required=True, help="CSV, one row per run")
    ap.add_argument("--table", help="Markdown table of the means")
    ap.add_argument("--plot", help="handover/peak trade-off figure (SVG or PNG)")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in [int(x) for x in a.uavs.split(",") if x]:
            for seed in range(1, a.seeds + 1):
                rows += rows_for(a.stwo, f"default N={n}", seed, ["--uavs", str(n), "--seed", str(seed)])
                print(f"beyond.py: default N={n} seed {seed} done", file=sys.stderr, flush=True)
        for seed in range(1, a.continuous_seeds + 1):
            path = os.path.join(tmp, f"continuous-{seed}.json")
            subprocess.run([a.stwo, "generate", *CONTINUOUS, "--seed", str(seed), "--out", path], check=True,
                           capture_output=True)
            rows += rows_for(a.stwo, "continuous", seed, ["--scenario", path])
            print(f"beyond.py: continuous seed {seed} done", file=sys.stderr, flush=True)
    with open(a.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)
    table = markdown(rows)
    print(table)
    if a.table:
        with open(a.table, "w") as f:
            f.write(table)
    if a.plot:
        plot(rows, a.plot)


if __name__ == "__main__":
    main()
