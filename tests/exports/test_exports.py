#!/usr/bin/python3
"""Checks of `stwo export` with outside tools (docs/FORMATS.md): GDAL's ogrinfo opens
the GeoJSON, the KML parses as XML with one gx:Track per UAV, CSV row counts
equal path lengths, lon/lat agree with PROJ's cs2cs, names with commas and
quotes survive CSV, kml is refused without a geo block.

    test_exports.py STWO_BINARY WORK_DIR
"""
import csv
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

failures = []
CRS, ORIGIN = "EPSG:32633", [500000.0, 5000000.0]  # UTM 33N: local (0, 0) lies near 15 E, 45.1 N


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def stwo(*args, expect=0):
    r = subprocess.run([STWO, *args], capture_output=True, text=True)
    if r.returncode != expect:
        sys.exit("stwo %s: status %d (expected %d): %s" % (" ".join(args), r.returncode, expect, r.stderr))
    return r


def cs2cs(x, y):
    out = subprocess.run(["cs2cs", "-f", "%.10f", CRS, "EPSG:4326"], input="%r %r\n" % (x + ORIGIN[0], y + ORIGIN[1]),
                         capture_output=True, text=True, check=True).stdout.split()
    return float(out[0]), float(out[1])  # (lat, lon): cs2cs follows EPSG:4326 axis order


def main():
    stwo("scenario", "--uavs", "25", "--out", "base.json")
    s = json.load(open("base.json"))
    s["base_stations"][0]["name"] = 'BS "one", the first'
    s["geo"] = {"crs": CRS, "origin": ORIGIN}
    json.dump(s, open("geo.json", "w"))
    stwo("plan", "--scenario", "geo.json", "--method", "stwo", "--out", "r.json")
    stwo("plan", "--scenario", "base.json", "--method", "vanilla", "--out", "local.json")
    r = json.load(open("r.json"))
    check(r["scenario"].get("geo") == {"crs": CRS, "origin": ORIGIN}, "the result keeps the geo block")
    res = r["scenario"]["grid"]["resolution_m"]
    n_uav, n_bs, n_bld = len(r["uavs"]), len(r["scenario"]["base_stations"]), len(r["scenario"]["buildings"])
    steps = len(r["links"][0]["load_gbps"])

    stwo("export", "r.json", "--format", "csv", "--out", "r.csv", "--step-s", "2")
    rows = list(csv.DictReader(open("r.csv", newline="")))
    check(open("r.csv").readline().strip() ==
          "uav_id,t,time_s,i,j,x_m,y_m,z_m,lon,lat,serving_bs,serving_bs_name,rsrp_dbm", "csv header")
    per_uav = {}
    for row in rows:
        per_uav.setdefault(int(row["uav_id"]), []).append(row)
    check(all(len(per_uav[u["id"]]) == len(u["path"]) for u in r["uavs"]), "csv rows per UAV = path length")
    u0 = r["uavs"][0]
    first = per_uav[u0["id"]][0]
    check(float(first["time_s"]) == 2 * u0["departure"] and int(first["i"]) == u0["path"][0][0], "csv first step")
    lat, lon = cs2cs(u0["path"][0][0] * res, u0["path"][0][1] * res)
    check(abs(float(first["lon"]) - lon) < 1e-8 and abs(float(first["lat"]) - lat) < 1e-8,
          "csv lon/lat = cs2cs (%s, %s vs %.8f, %.8f)" % (first["lon"], first["lat"], lon, lat))
    names = {row["serving_bs_name"] for row in rows if row["serving_bs"] == "0"}
    check(names <= {'BS "one", the first'}, "a BS name with quotes and commas survives CSV: %s" % names)

    stwo("export", "r.json", "--format", "links-csv", "--out", "links.csv")
    lrows = list(csv.DictReader(open("links.csv", newline="")))
    check(len(lrows) == len(r["links"]) * steps, "links-csv: one row per link and step (%d)" % len(lrows))
    check(all(abs(float(x["ratio"]) - float(x["load_gbps"]) / float(x["capacity_gbps"])) < 1e-12 for x in lrows),
          "links-csv ratio = load / capacity")

    stwo("export", "r.json", "--format", "geojson", "--out", "r.geojson", "--start-time", "2026-05-01T12:00:00Z")
    info = subprocess.run(["ogrinfo", "-ro", "-al", "-so", "r.geojson"], capture_output=True, text=True)
    count = re.search(r"Feature Count: (\d+)", info.stdout)
    check(info.returncode == 0 and count and int(count.group(1)) == n_uav + n_bs + n_bld,
          "ogrinfo opens the GeoJSON: %s features" % (count.group(1) if count else info.stderr.strip()))
    check("WGS 84" in info.stdout, "ogrinfo sees WGS 84 coordinates")
    g = json.load(open("r.geojson"))
    line = next(f for f in g["features"] if f["properties"]["kind"] == "uav")
    check(len(line["geometry"]["coordinates"]) == len(line["properties"]["datetimes"]), "one datetime per vertex")
    check(line["properties"]["datetimes"][0] == "2026-05-01T12:00:%02dZ" % u0["departure"], "--start-time")
    check(abs(line["geometry"]["coordinates"][0][0] - lon) < 1e-8, "GeoJSON lon/lat = cs2cs")

    stwo("export", "r.json", "--format", "kml", "--out", "r.kml")
    ns = {"k": "http://www.opengis.net/kml/2.2", "gx": "http://www.google.com/kml/ext/2.2"}
    root = ET.parse("r.kml").getroot()
    tracks = root.findall(".//gx:Track", ns)
    check(len(tracks) == n_uav, "KML: one gx:Track per UAV (%d)" % len(tracks))
    check(all(len(t.findall("k:when", ns)) == len(t.findall("gx:coord", ns)) == len(u["path"])
              for t, u in zip(tracks, r["uavs"])), "KML: a when and a coord per path step")
    check(any(p.text == 'BS "one", the first' for p in root.findall(".//k:Placemark/k:name", ns)), "KML names")
    check(len(root.findall(".//k:Polygon", ns)) == n_bld, "KML: one extruded Polygon per building")

    stwo("export", "r.json", "--format", "ns2", "--out", "r.ns2")
    moves = sum(1 for l in open("r.ns2") if "setdest" in l)
    check(moves == sum(len(u["path"]) - 1 for u in r["uavs"]), "ns2: one setdest per step")

    stwo("export", "local.json", "--format", "geojson", "--out", "local.geojson")
    lg = json.load(open("local.geojson"))
    lu = json.load(open("local.json"))["uavs"][0]
    check(lg.get("stwo_crs") == "local" and lg["features"][0]["geometry"]["coordinates"][0][:2] ==
          [lu["path"][0][0] * res, lu["path"][0][1] * res], "GeoJSON without geo: local metres, stwo_crs local")
    bad = stwo("export", "local.json", "--format", "kml", "--out", "no.kml", expect=1)
    check("geo" in bad.stderr and not os.path.exists("no.kml"), "kml refused without geo: " + bad.stderr.strip())
    bad = stwo("export", "r.json", "--format", "shp", "--out", "x", expect=2)
    check("--format" in bad.stderr, "unknown format is a usage error")
    bad = stwo("export", "r.json", "--format", "csv", "--start-time", "yesterday", "--out", "x", expect=2)
    check("--start-time" in bad.stderr and not os.path.exists("x"), "bad --start-time is a usage error")

    bad = stwo("report", "r.json", "local.json", "--out", "mixed.html", expect=1)
    check("local.json" in bad.stderr and "scenario" in bad.stderr and not os.path.exists("mixed.html"),
          "report refuses results of different scenarios: " + bad.stderr.strip())

    stwo("report", "r.json", "--out", "one.html")
    stwo("report", "r.json", "--out", "two.html")
    check(open("one.html").read() == open("two.html").read(), "report reruns are byte-identical")

    a = open("r.geojson").read()
    stwo("export", "r.json", "--format", "geojson", "--out", "again.geojson", "--start-time", "2026-05-01T12:00:00Z")
    check(open("again.geojson").read() == a, "reruns are byte-identical")


if __name__ == "__main__":
    STWO = os.path.abspath(sys.argv[1])
    os.makedirs(sys.argv[2], exist_ok=True)
    os.chdir(sys.argv[2])
    main()
    print("%d failed" % len(failures))
    sys.exit(1 if failures else 0)
