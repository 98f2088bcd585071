#!/usr/bin/env python3
"""Figures 2-4 and REPORT.md of `stwo reproduce` from its sweep directories.

    tools/report.py DIR

DIR holds the sweeps uavs/, rate/, capacity/ and ablation/, each with the
summary.csv that `stwo sweep` writes. Writes DIR/fig2a.png ... DIR/fig4b.svg
(mean over seeds with 95 % confidence bands, one colour per method) and
DIR/REPORT.md (our Table II beside the paper's, the paper's headline
reductions recomputed from ours, and, when DIR/beyond/ is there, the beyond-the-paper
table: NC, own traffic and handover costs against the PeakLoad bound).
"""
import csv
import json
import os
import sys

# The methods, their labels and their order come from DIR/methods.json, which
# `stwo reproduce` writes (`stwo methods --format json`); a method gets the palette's
# colour of its position there.
PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"]
METHODS, LABELS, COLOURS = [], {}, {}


def load_methods(out):
    path = os.path.join(out, "methods.json")
    try:
        with open(path) as f:
            rows = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"report.py: {path}: {e} (written by `stwo reproduce`)")
    for k, row in enumerate(rows):
        if row["paper"]:
            METHODS.append(row["name"])
        LABELS[row["name"]] = row["label"]
        COLOURS[row["name"]] = PALETTE[k % len(PALETTE)]

# Table II of the paper, copied as the reference: (PeakLoad %, Cong %, Hotspot %, AvgRSRP dBm, AvgLen m).
PAPER = {
    "Scalability (N = 200)": {"vanilla": (280.00, 15.92, 20.26, -78.05, 888.8),
                              "signal": (256.00, 21.22, 23.83, -75.30, 1042.7),
                              "stwo": (122.00, 5.82, 16.78, -77.21, 1128.2)},
    "Traffic rate (1500 Mbps)": {"vanilla": (252.00, 13.68, 18.95, -78.05, 889.1),
                                 "signal": (228.00, 19.53, 22.53, -75.30, 1042.9),
                                 "stwo": (117.00, 2.41, 13.28, -76.97, 1100.1)},
    "Backhaul capacity (50 Gbps)": {"vanilla": (168.00, 11.18, 19.74, -78.05, 889.1),
                                    "signal": (192.00, 16.67, 25.78, -75.30, 1042.9),
                                    "stwo": (108.00, 1.14, 5.98, -76.78, 1029.1)},
    "Ablation study": {"vanilla": (336.00, 20.13, 37.63, -78.05, 889.1),
                       "signal": (304.00, 23.70, 40.36, -75.30, 1042.9),
                       "optical": (140.00, 14.37, 21.06, -78.92, 1161.6),
                       "stwo": (140.00, 15.29, 20.79, -77.26, 1154.8)},
}


def load_summary(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def series(rows, param, method, metric, scale=1.0):
    # The CI is empty with one seed: no band then.
    pts = sorted((float(r[param]), float(r[metric + "_mean"]) * scale, float(r[metric + "_ci95"] or 0) * scale)
                 for r in rows if r["method"] == method)
    return [p[0] for p in pts], [p[1] for p in pts], [p[2] for p in pts]


def row_at(rows, param, value, method):
    for r in rows:
        if r["method"] == method and abs(float(r[param]) - value) < 1e-9:
            return r
    return None


def figures(out, data):
    try:
        import matplotlib
    except ImportError:
        sys.exit("report.py: the figures need matplotlib for %s (Debian: python3-matplotlib)" % sys.executable)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [
        ("fig2a", "uavs", "uavs", "congestion_ratio", "Number of UAVs", "Congestion ratio (%)"),
        ("fig2b", "uavs", "uavs", "peak_load", "Number of UAVs", "Peak offered-load ratio (%)"),
        ("fig2c", "rate", "rate_mbps", "congestion_ratio", "Per-UAV traffic rate (Mbps)", "Congestion ratio (%)"),
        ("fig2d", "rate", "rate_mbps", "peak_load", "Per-UAV traffic rate (Mbps)", "Peak offered-load ratio (%)"),
        ("fig3a", "capacity", "agg_core_gbps", "congestion_ratio", "AGG-Core capacity (Gbps)", "Congestion ratio (%)"),
        ("fig3b", "capacity", "agg_core_gbps", "peak_load_agg_core", "AGG-Core capacity (Gbps)",
         "Peak AGG-Core offered-load ratio (%)"),
        ("fig4a", "uavs", "uavs", "hotspot_ratio", "Number of UAVs", "Hotspot ratio, U > 0.8 (%)"),
        ("fig4b", "rate", "rate_mbps", "hotspot_ratio", "Per-UAV traffic rate (Mbps)", "Hotspot ratio, U > 0.8 (%)"),
    ]
    written = []
    for name, sweep, param, metric, xlabel, ylabel in panels:
        rows = data.get(sweep)
        if not rows:
            continue
        fig, ax = plt.subplots(figsize=(5.0, 3.6))
        for m in METHODS:
            xs, ys, cis = series(rows, param, m, metric, 100.0)
            if not xs:
                continue
            ax.plot(xs, ys, marker="o", ms=4, color=COLOURS[m], label=LABELS[m])
            ax.fill_between(xs, [y - c for y, c in zip(ys, cis)], [y + c for y, c in zip(ys, cis)],
                            color=COLOURS[m], alpha=0.18, linewidth=0)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        n = rows[0]["n"]
        seeds = "1 seed" if str(n) == "1" else f"{n} seeds, 95 % CI band"
        ax.set_title(f"Fig. {name[3:]}: mean of {seeds}", fontsize=9)
        fig.tight_layout()
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=130)
        plt.close(fig)
        written.append(name)
    return written


def ours(row):
    return (100 * float(row["peak_load_mean"]), 100 * float(row["congestion_ratio_mean"]),
            100 * float(row["hotspot_ratio_mean"]), float(row["avg_rsrp_dbm_mean"]),
            float(row["avg_length_m_mean"]), 100 * float(row["peak_load_agg_core_mean"]))


def reduction(base, new):
    return 100.0 * (base - new) / base if base else float("nan")


def report(out, data, figs):
    settings = [("Scalability (N = 200)", "uavs", "uavs", 200.0),
                ("Traffic rate (1500 Mbps)", "rate", "rate_mbps", 1500.0),
                ("Backhaul capacity (50 Gbps)", "capacity", "agg_core_gbps", 50.0),
                ("Ablation study", "ablation", "uavs", 240.0)]
    lines = ["# stwo reproduction of the paper's evaluation", "",
             "Produced by `stwo reproduce`; every number below is a mean over the seeds of each sweep "
             "(`n` in the summary files), computed from the `summary.csv` files next to this report. "
             "Paper values are copied from its Table II as the reference.", ""]
    n = None
    for _, sweep, _, _ in settings:
        if data.get(sweep):
            n = data[sweep][0]["n"]
            break
    lines += [f"Seeds per point: {n}. Settings: the embedded default scenario (README), N = 120 and "
              "1000 Mbps unless varied; the ablation (unstated in the paper) at N = 240, 1000 Mbps, "
              "default capacities.", "",
              "## Table II: ours beside the paper", "",
              "| setting | method | PeakLoad % (paper) | Cong % (paper) | Hotspot % (paper) | "
              "AvgRSRP dBm (paper) | AvgLen m (paper) | Peak AGG-Core % |",
              "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |"]
    measured = {}
    for title, sweep, param, value in settings:
        rows = data.get(sweep) or []
        for m in METHODS:
            r = row_at(rows, param, value, m)
            if r is None:
                continue
            o = ours(r)
            measured[(title, m)] = o
            p = PAPER[title].get(m)
            cells = []
            for k, fmt in enumerate(["{:.2f}", "{:.2f}", "{:.2f}", "{:.2f}", "{:.1f}"]):
                cells.append(fmt.format(o[k]) + (" (" + fmt.format(p[k]) + ")" if p else " (—)"))
            lines.append(f"| {title} | {LABELS[m]} | " + " | ".join(cells) + f" | {o[5]:.2f} |")
    lines += ["", "## The paper's headline reductions, recomputed from ours", "",
              "| claim | paper | ours |", "| --- | ---: | ---: |"]

    def claim(text, paper_value, title, base_method, metric_index, new_method="stwo"):
        a, b = measured.get((title, base_method)), measured.get((title, new_method))
        if a and b:
            lines.append(f"| {text} | {paper_value:.1f} % | {reduction(a[metric_index], b[metric_index]):.1f} % |")

    s200, r1500, c50 = "Scalability (N = 200)", "Traffic rate (1500 Mbps)", "Backhaul capacity (50 Gbps)"
    claim("PeakLoad reduction vs Vanilla, N = 200", 56.4, s200, "vanilla", 0)
    claim("PeakLoad reduction vs Signal-Aware, N = 200", 52.3, s200, "signal", 0)
    claim("Congestion reduction vs Vanilla, N = 200 (from Table II)", reduction(15.92, 5.82), s200, "vanilla", 1)
    claim("Congestion reduction vs Signal-Aware, N = 200", 72.6, s200, "signal", 1)
    claim("PeakLoad reduction vs Vanilla, 1500 Mbps", 53.6, r1500, "vanilla", 0)
    claim("PeakLoad reduction vs Signal-Aware, 1500 Mbps", 48.7, r1500, "signal", 0)
    claim("Peak AGG-Core reduction vs Vanilla, 50 Gbps", 35.7, c50, "vanilla", 5)
    claim("Peak AGG-Core reduction vs Signal-Aware, 50 Gbps", 43.8, c50, "signal", 5)
    claim("Congestion reduction vs Signal-Aware, 50 Gbps (from Table II)", reduction(16.67, 1.14), c50, "signal", 1)

    v200, s_200, t200 = (measured.get((s200, m)) for m in ("vanilla", "signal", "stwo"))
    lines += ["", "## Where we differ, and why", ""]
    if v200 and s_200 and t200:
        lines.append(
            f"At N = 200 our baselines are Vanilla {v200[0]:.0f} % / {v200[4]:.0f} m / {v200[3]:.2f} dBm and "
            f"Signal-Aware {s_200[0]:.0f} % / {s_200[4]:.0f} m / {s_200[3]:.2f} dBm against the paper's "
            f"280 % / 889 m / −78.05 dBm and 256 % / 1043 m / −75.30 dBm; STWO reaches {t200[0]:.0f} % "
            f"PeakLoad and {t200[1]:.2f} % congestion against the paper's 122 % and 5.82 %.")
    lines += [
        "",
        "The paper does not give its layout (building, BS and start positions, BS heights, the BS-AGG "
        "mapping) nor its random seeds, so neither our baselines nor STWO can match its numbers "
        "exactly; our layout is documented in the README. The qualitative picture is the paper's: "
        "the load-blind baselines funnel the final approach to the shared goal into one BS and its "
        "backhaul, while both sequential load-aware planners spread the traffic and cut the peak "
        "and the congestion by large factors. Two modelling choices explain most remaining "
        "differences. First, our planners are exact: with waits off, a load-aware UAV that would "
        "meet congestion flies loops where some BS is idle until it passes (a loop step costs only "
        "the distance), so STWO's congestion is lower and its paths longer than the paper's. "
        "Second, the −88 dBm attach floor of our default bounds how far from its strongest BS a UAV "
        "may be served, which keeps STWO's AvgRSRP close to Vanilla's; the paper's Optical-only "
        "AvgRSRP suggests a floor too but does not state it. STWO's own parameters are the paper's "
        "(Table I) and were not tuned to its STWO numbers. Only the baselines' PeakLoad, AvgLen and "
        "AvgRSRP at N = 200 were calibrated (tools/calibrate.py); their congestion and hotspot "
        "ratios come out higher than the paper's because those shares depend on how long the "
        "load stays above the threshold within the window t = 0..T_end, that is on the unknown "
        "start distribution and departure times, which we did not fit.",
        ""]
    lines += beyond_section(out)
    lines += ["## Figures", ""]
    for f in figs:
        lines.append(f"- `{f}.png` / `{f}.svg`")
    lines.append("")
    with open(os.path.join(out, "REPORT.md"), "w") as fh:
        fh.write("\n".join(lines))


def beyond_section(out):
    """The beyond-the-paper table from DIR/beyond/{methods,own,handover}/summary.csv and bound.csv."""
    base = os.path.join(out, "beyond")
    parts = [("methods", None), ("own", "count_own_traffic"), ("handover", "handover_cost")]
    paths = [os.path.join(base, p, "summary.csv") for p, _ in parts] + [os.path.join(base, "bound.csv")]
    if not all(os.path.exists(p) for p in paths):
        return []
    bounds = [float(r["peak_load_lower_bound"]) for r in load_summary(paths[-1])]
    bound = sum(bounds) / len(bounds)
    rows = []
    for (part, param), path in zip(parts, paths):
        for r in load_summary(path):
            name = LABELS[r["method"]]
            if param == "count_own_traffic":
                name += " + own traffic"
            elif param == "handover_cost":
                name += f" + handover cost {float(r[param]):g}"
            rows.append((name, r))
    n, uavs = rows[0][1]["n"], rows[0][1]["uavs"]
    lines = ["## Beyond the paper", "",
             f"N = {float(uavs):g} on the default scenario, {n} seeds. The bound is `stwo bound`'s proven lower "
             f"bound on the PeakLoad of every plan (mean {100 * bound:.2f} %); gap = PeakLoad − bound in points "
             "(a mean gap of 0 means every seed's peak is optimal). STWO-NC is negotiated-congestion "
             "re-planning from the STWO plan; own traffic counts each UAV's rate in the load it plans against; "
             "a handover cost is charged per change of serving BS (the BS is then a choice of the search).", "",
             "| method | PeakLoad % | gap (pt) | Cong % | AvgLen m | makespan | handovers | AvgRSRP dBm | time ms |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for name, r in rows:
        peak = 100 * float(r["peak_load_mean"])
        lines.append(f"| {name} | {peak:.2f} | {peak - 100 * bound:.2f} | {100 * float(r['congestion_ratio_mean']):.2f} | "
                     f"{float(r['avg_length_m_mean']):.1f} | {float(r['makespan_mean']):.1f} | "
                     f"{float(r['handovers_mean']):.0f} | {float(r['avg_rsrp_dbm_mean']):.2f} | "
                     f"{float(r['wall_ms_mean']):.0f} |")
    return lines + [""]


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    out = argv[1]
    data = {}
    for sweep in ("uavs", "rate", "capacity", "ablation"):
        path = os.path.join(out, sweep, "summary.csv")
        if os.path.exists(path):
            data[sweep] = load_summary(path)
    if not data:
        print(f"report.py: no sweep summaries under {out}", file=sys.stderr)
        return 1
    load_methods(out)
    figs = figures(out, data)
    report(out, data, figs)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
