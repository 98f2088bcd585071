#!/usr/bin/env python3
"""Growth of plan time and peak memory against grid side, UAV count and BS count.

Runs `stwo generate` and `stwo plan` (the CLI a user runs) for each point, timing the
whole plan command and reading its peak resident set from /usr/bin/time. Writes one CSV row
per (sweep, value, method) and prints the fitted growth exponent of each sweep (least squares
of log time against log value). Each point is the fastest of --repeat runs (this shared VM's
timings vary by up to a third between runs; its peak memory does not); the repeats go round all
of a sweep's points. A run past --timeout is recorded as such, not fitted.

    python3 tools/growth.py --stwo build/stwo --out docs/growth.csv --plot docs/growth.svg
"""
import argparse, csv, json, math, os, subprocess, sys, tempfile, time

SWEEPS = {
    # name: (values, generate options for a value)
    "side": ([100, 200, 300, 400],
             lambda v: ["--width", str(v), "--height", str(v), "--buildings", str(v // 2), "--bs", "20",
                        "--aggs", "6", "--uavs", "100", "--goals", "4", "--rsrp-min-dbm", "-100"]),
    "uavs": ([100, 200, 400, 700, 1000],
             lambda v: ["--width", "100", "--height", "100", "--buildings", "10", "--bs", "20", "--aggs", "6",
                        "--uavs", str(v), "--goals", "4", "--rsrp-min-dbm", "-100"]),
    "bs": ([5, 10, 25, 50, 100],
           lambda v: ["--width", "100", "--height", "100", "--buildings", "10", "--bs", str(v), "--aggs",
                      str(max(3, v // 3)), "--uavs", "100", "--goals", "4", "--rsrp-min-dbm", "-100"]),
}


def run_plan(stwo, scenario, method, timeout, extra):
    out = scenario + "." + method + ".json"
    cmd = ["/usr/bin/time", "-f", "%e %M", stwo, "plan", "--scenario", scenario, "--method", method,
           "--out", out, "--no-timing"] + extra
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, None, None
    if p.returncode != 0:
        sys.exit(f"growth: {' '.join(cmd)} failed:\n{p.stderr}")
    wall, rss_kb = p.stderr.strip().splitlines()[-1].split()
    with open(out) as f:
        stats = json.load(f)["stats"]
    os.remove(out)
    return float(wall), int(rss_kb) / 1024.0, stats.get("expansions")


def fit(points):
    pts = [(math.log(v), math.log(t)) for v, t in points if t]
    if len(pts) < 2:
        return None
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    return sum((x - mx) * (y - my) for x, y in pts) / sxx


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stwo", default="build/stwo")
    ap.add_argument("--out", help="CSV to write (required unless --from-csv)")
    ap.add_argument("--methods", default="vanilla,stwo")
    ap.add_argument("--sweeps", default="side,uavs,bs")
    ap.add_argument("--timeout", type=float, default=150)
    ap.add_argument("--repeat", type=int, default=3, help="runs per point; the fastest is kept")
    ap.add_argument("--seed", default="1")
    ap.add_argument("--plot", help="also draw the curves into this SVG/PNG (matplotlib)")
    ap.add_argument("--from-csv", help="read the rows from this CSV instead of running (to re-fit or re-plot)")
    args = ap.parse_args()
    rows = []
    if not args.out and not args.from_csv:
        ap.error("--out is required")
    if args.from_csv:
        with open(args.from_csv) as f:
            rows = [dict(r, value=int(r["value"])) for r in csv.DictReader(f)]
        report(rows, args)
        return
    with tempfile.TemporaryDirectory() as tmp:
        for sweep in args.sweeps.split(","):
            values, options = SWEEPS[sweep]
            for method in args.methods.split(","):
                best = {v: None for v in values}
                timed_out = set()
                # Repeats go round all the points, so a slow spell of the VM
                # does not fall on one point's every run.
                for _ in range(args.repeat):
                    for v in values:
                        scenario = os.path.join(tmp, f"{sweep}-{v}.json")
                        if not os.path.exists(scenario):
                            subprocess.run([args.stwo, "generate", "--seed", args.seed, "--out", scenario] +
                                           options(v), check=True, capture_output=True)
                        if any(t <= v for t in timed_out):  # this or a smaller point timed out
                            continue
                        wall, rss, exp = run_plan(args.stwo, scenario, method, args.timeout, [])
                        if wall is None:
                            timed_out.add(v)
                        elif best[v] is None or wall < best[v][0]:
                            best[v] = (wall, rss, exp)
                for v in values:
                    wall, rss, exp = best[v] if best[v] and v not in timed_out else (None, None, None)
                    rows.append({"sweep": sweep, "value": v, "method": method,
                                 "wall_s": "" if wall is None else f"{wall:.2f}",
                                 "peak_mb": "" if rss is None else f"{rss:.0f}",
                                 "expansions": "" if exp is None else exp,
                                 "note": "" if wall is not None else f"over {args.timeout:.0f} s"})
                    print(rows[-1], file=sys.stderr, flush=True)
    with open(args.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    report(rows, args)


def report(rows, args):
    for sweep in args.sweeps.split(","):
        for method in args.methods.split(","):
            pts = [(r["value"], float(r["wall_s"])) for r in rows
                   if r["sweep"] == sweep and r["method"] == method and r["wall_s"]]
            e = fit(pts)
            print(f"{sweep:5s} {method:8s} time ~ {sweep}^{e:.2f}" if e is not None else f"{sweep} {method}: too few points")
    if args.plot:
        plot(rows, args.sweeps.split(","), args.methods.split(","), args.plot)


def plot(rows, sweeps, methods, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    labels = {"side": "grid side (nodes)", "uavs": "UAVs", "bs": "base stations"}
    fig, axes = plt.subplots(2, len(sweeps), figsize=(4 * len(sweeps), 6.5), squeeze=False)
    for c, sweep in enumerate(sweeps):
        for method in methods:
            pts = [r for r in rows if r["sweep"] == sweep and r["method"] == method and r["wall_s"]]
            xs = [r["value"] for r in pts]
            axes[0][c].loglog(xs, [float(r["wall_s"]) for r in pts], "o-", label=method)
            axes[1][c].loglog(xs, [float(r["peak_mb"]) for r in pts], "o-", label=method)
        axes[0][c].set_title(f"against {labels.get(sweep, sweep)}")
        axes[1][c].set_xlabel(labels.get(sweep, sweep))
    axes[0][0].set_ylabel("plan command, wall s")
    axes[1][0].set_ylabel("peak resident MB")
    axes[0][0].legend()
    fig.tight_layout()
    fig.savefig(path)


if __name__ == "__main__":
    main()
