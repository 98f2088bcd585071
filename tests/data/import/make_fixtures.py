#!/usr/bin/env python3
"""Writes the import fixtures: a synthetic district of a few dozen buildings
around a real lon/lat (Berlin-Mitte, 13.40 E 52.52 N; UTM zone 33N) in
GeoJSON, with every kind of height tag and every kind of feature to skip,
OpenCelliD CSVs with and without header, site points, a backhaul CSV and a
tiny OSM XML file. The Shapefile and GeoPackage are made from the GeoJSON:

    python3 make_fixtures.py
    ogr2ogr -f GPKG district.gpkg district.geojson
    ogr2ogr -t_srs EPSG:32633 -sql "SELECT height, building FROM district WHERE OGR_GEOMETRY='POLYGON' \
        OR OGR_GEOMETRY='MULTIPOLYGON'" -nlt PROMOTE_TO_MULTI district_utm.shp district.geojson
"""
import json
import math

LON0, LAT0 = 13.4000, 52.5200
M_PER_DEG_LAT = 111_250.0
M_PER_DEG_LON = 111_320.0 * math.cos(math.radians(LAT0))


def ll(x, y):
    """Local metres (rough) to lon/lat, rounded to 1e-7 degrees."""
    return [round(LON0 + x / M_PER_DEG_LON, 7), round(LAT0 + y / M_PER_DEG_LAT, 7)]


def rect(x, y, w, h):
    return [ll(x, y), ll(x + w, y), ll(x + w, y + h), ll(x, y + h), ll(x, y)]


def feature(osm_id, geometry, **tags):
    return {"type": "Feature", "id": osm_id, "properties": {"@id": osm_id, **tags}, "geometry": geometry}


def polygon(*rings):
    return {"type": "Polygon", "coordinates": list(rings)}


features = []
# A 5 x 5 lattice of blocks; tags cycle through the height rules.
tag_cycle = [
    {"building": "yes", "height": "12 m"},
    {"building": "yes", "height": "12.5"},
    {"building": "yes", "height": "40 ft"},
    {"building": "apartments", "building:levels": "4", "roof:levels": "1"},
    {"building": "office", "num_floors": 6},
    {"building": "yes", "building:levels": "2;4;11"},
    {"building": "yes"},
]
n = 0
for row in range(5):
    for col in range(5):
        x, y = 40 + col * 110, 40 + row * 90
        tags = dict(tag_cycle[n % len(tag_cycle)])
        if (row, col) in ((1, 1), (3, 3)):
            tags = {"building": "commercial", "height": "120"}  # taller than the 100 m flight altitude
        if (row + col) % 3 == 0:  # an L shape
            ring = [ll(x, y), ll(x + 60, y), ll(x + 60, y + 25), ll(x + 30, y + 25), ll(x + 30, y + 50),
                    ll(x, y + 50), ll(x, y)]
        else:
            ring = rect(x, y, 55, 45)
        features.append(feature(f"way/{1000 + n}", polygon(ring), **tags))
        n += 1
# A courtyard block in two parts, one with a hole (a MultiPolygon relation).
features.append(feature("relation/2001", {"type": "MultiPolygon", "coordinates": [
    [rect(600, 40, 80, 80), rect(625, 65, 30, 30)[::-1]],
    [rect(600, 140, 40, 30)]]}, building="yes", height="30"))
# A part starting above the flight altitude (flown under) and one starting at level 2.
features.append(feature("way/3001", polygon(rect(600, 200, 40, 40)), **{"building:part": "yes", "min_height": "110",
                                                                          "height": "140"}))
features.append(feature("way/3002", polygon(rect(600, 260, 40, 40)), **{"building": "yes", "building:levels": "8",
                                                                          "building:min_level": "2"}))
# A height that does not parse: counted, the default is used.
features.append(feature("way/3003", polygon(rect(600, 320, 40, 40)), building="yes", height="tall"))
# What is not a building footprint.
features.append(feature("way/4001", polygon(rect(600, 380, 40, 40)), building="no"))
features.append(feature("way/4002", polygon(rect(500, 470, 40, 20)), landuse="grass"))
features.append(feature("node/4003", {"type": "Point", "coordinates": ll(45, 40)}, entrance="yes", building="yes"))
features.append(feature("way/4004", {"type": "LineString", "coordinates": [ll(0, 0), ll(100, 0)]}, barrier="wall"))
features.append(feature("way/4005", polygon([ll(700, 200), ll(740, 240), ll(740, 200), ll(700, 240), ll(700, 200)]),
                        building="yes"))  # a bow tie: self-intersecting
features.append(feature("way/4006", polygon([ll(700, 300), ll(740, 300), ll(740, 300), ll(700, 300)]),
                        building="yes"))  # 2 distinct points

with open("district.geojson", "w") as f:
    json.dump({"type": "FeatureCollection", "features": features}, f, indent=1)
    f.write("\n")

# OpenCelliD cells: pairs closer than 30 m merge; one GSM cell; one far outside.
cells = [("LTE", 50, 50), ("LTE", 60, 62), ("LTE", 300, 60), ("NR", 560, 60), ("LTE", 560, 75),
         ("LTE", 60, 440), ("UMTS", 300, 300), ("LTE", 600, 440), ("GSM", 250, 200), ("LTE", 5000, 5000)]
header = "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,averageSignal\n"
rows = []
for k, (radio, x, y) in enumerate(cells):
    lon, lat = ll(x, y)
    rows.append(f"{radio},262,2,{1200 + k},{50000 + k},0,{lon},{lat},1000,5,1,1459813988,1459813988,0\n")
with open("cells.csv", "w") as f:
    f.write(header + "".join(rows))
with open("cells_noheader.csv", "w") as f:
    f.write("".join(rows))
with open("cells_bad.csv", "w") as f:
    f.write(header + rows[0] + rows[1].rsplit(",", 3)[0] + "\n" + rows[2])
with open("sites.geojson", "w") as f:
    json.dump({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": f"S{k}", "radio": radio},
         "geometry": {"type": "Point", "coordinates": ll(x, y)}} for k, (radio, x, y) in enumerate(cells[:6])]},
        f, indent=1)
    f.write("\n")
with open("backhaul.csv", "w") as f:
    f.write("bs,agg\n262-2-1200-50000,A\n262-2-1202-50002,A\n262-2-1203-50003,B\n262-2-1205-50005,B\n"
            "262-2-1206-50006,B\n262-2-1207-50007,A\n262-2-1208-50008,A\n")

# A tiny OSM extract: two tagged building ways, a multipolygon relation with a
# hole, an entrance node and a road.
nodes, ways = [], []


def node(nid, x, y, tags=""):
    lon, lat = ll(x, y)
    nodes.append(f'  <node id="{nid}" version="1" lat="{lat}" lon="{lon}">{tags}</node>')


def way(wid, refs, tags):
    nd = "".join(f'<nd ref="{r}"/>' for r in refs)
    tg = "".join(f'<tag k="{k}" v="{v}"/>' for k, v in tags.items())
    ways.append(f'  <way id="{wid}" version="1">{nd}{tg}</way>')


def square(first_id, x, y, w, h):
    for k, (dx, dy) in enumerate([(0, 0), (w, 0), (w, h), (0, h)]):
        node(first_id + k, x + dx, y + dy)
    return [first_id, first_id + 1, first_id + 2, first_id + 3, first_id]


way(10, square(100, 0, 0, 40, 30), {"building": "yes", "height": "25 m"})
way(11, square(110, 100, 0, 40, 30), {"building": "yes", "building:levels": "5"})
way(12, square(120, 200, 0, 80, 80), {})
way(13, square(130, 220, 20, 40, 40), {})
node(140, 20, 0, '<tag k="entrance" v="yes"/>')
node(141, 0, -20)
node(142, 280, -20)
way(14, [141, 142], {"highway": "residential"})
relation = ('  <relation id="20" version="1"><member type="way" ref="12" role="outer"/>'
            '<member type="way" ref="13" role="inner"/><tag k="type" v="multipolygon"/>'
            '<tag k="building" v="yes"/><tag k="height" v="40 ft"/></relation>')
with open("district.osm", "w") as f:
    f.write('<?xml version="1.0" encoding="UTF-8"?>\n<osm version="0.6" generator="make_fixtures.py">\n')
    f.write("\n".join(nodes + ways + [relation]) + "\n</osm>\n")
