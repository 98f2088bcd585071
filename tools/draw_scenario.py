#!/usr/bin/env python3
"""Draws a stwo scenario file as SVG: buildings (dark: no-fly, light: flown
over but blocking radio), base stations coloured by aggregation node, their
line-of-sight attach range, the UAV start region, starts and the goal.

    build/stwo scenario --out s.json && tools/draw_scenario.py s.json docs/default-scenario.svg

For results (paths, serving BSs, link load over time) use `stwo report`, the
interactive HTML page; this script draws a scenario alone.
"""
import json
import math
import sys


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    with open(argv[1]) as f:
        s = json.load(f)
    res = s["grid"]["resolution_m"]
    width_m = (s["grid"]["width"] - 1) * res
    height_m = (s["grid"]["height"] - 1) * res
    alt = s.get("altitude_m", 100.0)
    scale = 600.0 / max(width_m, height_m)
    pad = 40
    W, H = width_m * scale + 2 * pad + 230, height_m * scale + 2 * pad + 80

    def X(x):
        return pad + x * scale

    def Y(y):  # north up
        return pad + (height_m - y) * scale

    links = {l["name"]: l for l in s["links"]}
    aggs = []
    for bs in s["base_stations"]:
        core = [n for n in bs["backhaul"] if links.get(n, {}).get("kind") == "agg_core"]
        key = core[0] if core else bs["backhaul"][-1]
        if key not in aggs:
            aggs.append(key)
    palette = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"]
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W:.0f}" height="{H:.0f}" '
           f'font-family="sans-serif" font-size="12">',
           f'<rect x="0" y="0" width="{W:.0f}" height="{H:.0f}" fill="white"/>',
           f'<clipPath id="map"><rect x="{X(0):.1f}" y="{Y(height_m):.1f}" width="{width_m*scale:.1f}" '
           f'height="{height_m*scale:.1f}"/></clipPath>',
           f'<rect x="{X(0):.1f}" y="{Y(height_m):.1f}" width="{width_m*scale:.1f}" '
           f'height="{height_m*scale:.1f}" fill="#f7f7f7" stroke="#999"/>']
    # Attach range with line of sight: RSRP >= floor, i.e. 3-D distance <= 10^((P0-floor)/20).
    radio = s.get("radio", {})
    floor = radio.get("rsrp_min_dbm")
    gen = s.get("uav_generator")
    if gen:
        x0, y0, x1, y1 = gen["start_region"]
        out.append(f'<rect x="{X(x0):.1f}" y="{Y(y1):.1f}" width="{(x1-x0)*scale:.1f}" '
                   f'height="{(y1-y0)*scale:.1f}" fill="#fff3c4" stroke="#d9b100" stroke-dasharray="6,4"/>')
        out.append(f'<text x="{X(x0)+4:.1f}" y="{Y(y1)+14:.1f}" fill="#8a7000">start region</text>')
    labels = len(s["buildings"]) <= 12  # a real district has too many to label
    for b in s["buildings"]:
        # No-fly when the solid spans the altitude; a part starting above it is flown under.
        tall = b["height_m"] >= alt and b.get("min_height_m", 0.0) <= alt
        fill = "#555" if tall else "#bbb"
        if "footprint" in b:  # polygon form (docs/FORMATS.md): outer ring and holes, even-odd fill
            rings = [b["footprint"]] + b.get("holes", [])
            d = " ".join("M " + " L ".join(f"{X(x):.1f},{Y(y):.1f}" for x, y in r) + " Z" for r in rings)
            out.append(f'<path d="{d}" fill="{fill}" fill-rule="evenodd" stroke="#333" stroke-width="0.6"/>')
            xs = [p[0] for p in b["footprint"]]
            ys = [p[1] for p in b["footprint"]]
            x0, y0 = min(xs), min(ys)
        else:
            out.append(f'<rect x="{X(b["x0"]):.1f}" y="{Y(b["y1"]):.1f}" width="{(b["x1"]-b["x0"])*scale:.1f}" '
                       f'height="{(b["y1"]-b["y0"])*scale:.1f}" fill="{fill}" stroke="#333"/>')
            x0, y0 = b["x0"], b["y0"]
        if labels:
            out.append(f'<text x="{X(x0)+3:.1f}" y="{Y(y0)-4:.1f}" fill="{"white" if tall else "#222"}">'
                       f'{b.get("name","")} {b["height_m"]:.0f} m</text>')
    for u in s.get("uavs", []):
        out.append(f'<circle cx="{X(u["start"][0]):.1f}" cy="{Y(u["start"][1]):.1f}" r="1.6" fill="#777"/>')
    for i, bs in enumerate(s["base_stations"]):
        core = [n for n in bs["backhaul"] if links.get(n, {}).get("kind") == "agg_core"]
        colour = palette[aggs.index(core[0] if core else bs["backhaul"][-1]) % len(palette)]
        if floor is not None:
            d = 10 ** ((radio.get("p0_dbm", -35.0) - floor) / 20.0)
            dz = alt - bs["height_m"]
            if d > abs(dz):
                r = math.sqrt(d * d - dz * dz) * scale
                out.append(f'<circle cx="{X(bs["x"]):.1f}" cy="{Y(bs["y"]):.1f}" r="{r:.1f}" fill="none" '
                           f'stroke="{colour}" stroke-opacity="0.5" stroke-dasharray="3,3" clip-path="url(#map)"/>')
        out.append(f'<polygon points="{X(bs["x"]):.1f},{Y(bs["y"])-8:.1f} {X(bs["x"])-7:.1f},{Y(bs["y"])+6:.1f} '
                   f'{X(bs["x"])+7:.1f},{Y(bs["y"])+6:.1f}" fill="{colour}"/>')
        # Few BSs: name, height and backhaul path; an imported city's many: the name only.
        few = len(s["base_stations"]) <= 5
        label = f'{bs["name"]} ({bs["height_m"]:.0f} m) &#8594; {" &#8594; ".join(bs["backhaul"])}' if few else bs["name"]
        size = "" if few else ' font-size="10"'
        out.append(f'<text x="{X(bs["x"])+9:.1f}" y="{Y(bs["y"])+4:.1f}" fill="{colour}"{size}>{label}</text>')
    goals = {tuple(u["goal"]) for u in s.get("uavs", [])}
    if gen:
        goals.add(tuple(gen["goal"]))
    for gx, gy in goals:
        out.append(f'<circle cx="{X(gx):.1f}" cy="{Y(gy):.1f}" r="6" fill="none" stroke="black" stroke-width="2"/>')
        out.append(f'<text x="{X(gx)+8:.1f}" y="{Y(gy)-8:.1f}">goal ({gx:.0f}, {gy:.0f})</text>')
    legend_y = Y(0) + 30
    lines = [f'{s.get("name","")}: {s["grid"]["width"]} x {s["grid"]["height"]} nodes at {res:g} m, '
             f'UAV altitude {alt:g} m; 0 m at lower left, x east, y north',
             'dark: no-fly buildings; light: flown over (or under) but blocking radio; grey dots: UAV starts',
             'BS colour = aggregation node' + (f'; dashed circles: line-of-sight range of the {floor:g} dBm '
                                                f'attach floor' if floor is not None else '')]
    for k, line in enumerate(lines):
        out.append(f'<text x="{pad}" y="{legend_y + 18 * k:.0f}">{line}</text>')
    out.append("</svg>")
    with open(argv[2], "w") as f:
        f.write("\n".join(out) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
