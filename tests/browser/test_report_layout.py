"""What a new user sees in `stwo report` (run from test_report.py): the first
view is not empty, the link-load chart has a legend of its own, the metrics
carry the CLI's labels and units, and nothing is cut off at 900 and 1400 px
wide. Each test takes the browser, the `check` recorder and what it needs."""
import re


def busiest_step(result):
    """The last step with the most UAVs airborne (departure..arrival), and how many."""
    steps = len(result["links"][0]["load_gbps"])
    flying = [0] * steps
    for u in result["uavs"]:
        for s in range(len(u["path"])):
            flying[u["departure"] + s] += 1
    best = max(range(steps), key=lambda s: (flying[s], s))
    return best, flying[best]


def test_first_view(browser, check, result):
    """Right after loading (no #t= in the URL): the busiest step, its UAVs drawn, a fleet panel."""
    t, flying = busiest_step(result)
    check(t > 0 and browser.eval("window.stwoReport.time()") == t,
          "the first view opens at the last busiest step t = %d (%d UAVs airborne, trails so far), not t = 0" % (t, flying))
    drawn = browser.eval("window.stwoReport.uavIds.filter(id => window.stwoReport.uavPixel(id) !== null).length")
    check(drawn == flying, "the first view draws every airborne UAV (%d of %d)" % (drawn, flying))
    check(browser.eval("window.stwoReport.selectedUav()") is None, "no UAV is selected at first")
    check(browser.eval("document.getElementById('panel-title').textContent") == "Fleet", "the panel shows the fleet")
    info = browser.eval("document.getElementById('uav-info').textContent")
    check(("%d of %d UAVs airborne" % (flying, len(result["uavs"]))) in info and "busiest link" in info,
          "the fleet panel says how many fly and the busiest link: %r" % info.split("\n")[0])
    inked = browser.eval("(c => { const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;"
                         " let n = 0; for (let i = 3; i < d.length; i += 4) n += d[i] > 0; return n; })"
                         "(document.getElementById('uav-chart'))")
    check(inked > 1000, "the fleet chart is drawn (%d inked pixels)" % inked)


def test_link_legend(browser, check, scenario):
    names = browser.eval("Array.from(document.querySelectorAll('#link-legend .link-item'), e => e.textContent)")
    check(names == [l["name"] for l in scenario["links"]], "the link legend names every link: %s" % names)
    link_colours = browser.eval("Array.from(document.querySelectorAll('#link-legend .line-swatch'),"
                                " e => getComputedStyle(e).backgroundColor)")
    bs_colours = browser.eval("Array.from(document.querySelectorAll('#legend .swatch'),"
                              " e => getComputedStyle(e).backgroundColor)")[:-1]
    check(len(set(link_colours)) == len(scenario["links"]) and not set(link_colours) & set(bs_colours),
          "links have colours of their own, none a BS's: %s" % link_colours)


def cli_compare_table(stwo):
    """`stwo compare` on the same plans: {label: {method label: shown value}}."""
    out = stwo("compare", "--uavs", "200", "--methods", "vanilla,stwo").stdout.splitlines()
    header = out[1].split()
    table = {label: {} for label in header[1:]}
    for row in out[2:4]:
        method, *values = row.rsplit(None, len(header) - 1)
        for label, v in zip(header[1:], values):
            table[label][method] = v
    return table


def test_metric_labels(browser, check, stwo, results):
    rows = browser.eval("Array.from(document.querySelectorAll('#metrics tr'), tr => Array.from(tr.children,"
                        " c => [c.textContent, c.dataset.method || '']))")
    columns = [m for _, m in rows[0][1:]]
    shown = {r[0][0]: {m: v for (v, _), m in zip(r[1:], columns)} for r in rows[1:]}
    labels = list(shown)
    check(all(re.fullmatch(r"[A-Z][A-Za-z]*( [A-Z][A-Za-z-]*)?(\([A-Za-z%]+\))?", l) for l in labels),
          "metric labels are the CLI's kind (Name(unit)), no snake_case key: %s" % labels)
    cli = cli_compare_table(stwo)
    method_label = {m: rows[0][1 + i][0].split(" (")[0] for i, m in enumerate(columns)}
    for label, per_method in cli.items():
        if label == "Time(ms)":  # a timing, not in a result written with --no-timing
            continue
        want = {m: per_method.get(method_label[m]) for m in columns}
        check(label in shown and shown[label] == want,
              "metric %s as the CLI prints it: report %s, compare %s" % (label, shown.get(label), want))
    peak = {m: "%.2f" % (100 * results[m]["metrics"]["peak_load"]) for m in columns}
    check(shown.get("PeakLoad(%)") == peak, "PeakLoad(%%) is the stored ratio in %%: %s" % peak)


def box(browser, selector):
    return browser.eval("Array.from(document.querySelectorAll(%r), e => (r => [r.left, r.top, r.right, r.bottom])"
                        "(e.getBoundingClientRect()))" % selector)


def overlaps(a, b):
    return a["x"] < b["x"] + b["w"] and b["x"] < a["x"] + a["w"] and a["y"] < b["y"] + b["h"] and b["y"] < a["y"] + a["h"]


def test_nothing_clipped(browser, check, scenario):
    parts = ["header", "#controls", "#map-wrap", "#legend", "#uav-panel", "#load-chart", "#link-legend",
             "#load-hover", "#metrics", "#metrics tr", "footer"]
    want_labels = {b["name"] for b in scenario["base_stations"]} | \
        {b["backhaul"][0].split("-")[1] for b in scenario["base_stations"]}  # BS1-AGG1: AGG1
    for width, height in ((900, 900), (1400, 900)):
        browser.call("Emulation.setDeviceMetricsOverride", width=width, height=height, deviceScaleFactor=1,
                     mobile=False)
        browser.eval("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        browser.eval("window.stwoReport.setTime(window.stwoReport.time())")
        vw, vh = browser.eval("[innerWidth, innerHeight]")
        check(vw == width, "viewport %d x %d" % (vw, vh))
        check(browser.eval("document.documentElement.scrollWidth") <= vw, "%d px: no horizontal scrolling" % width)
        for part in parts:  # below 1000 px the panels stack and the page scrolls down, never sideways
            boxes = box(browser, part)
            out = [[round(v) for v in b] for b in boxes
                   if b[0] < 0 or b[2] > vw + 0.5 or (width >= 1000 and b[3] > vh + 0.5)]
            check(boxes and not out, "%d px: %s inside the %s (outside: %s)" % (
                width, part, "width" if width < 1000 else "screen", out))
        if width >= 1000:
            check(browser.eval("document.documentElement.scrollHeight") <= vh, "%d px: the page fits one screen" % width)
            check(browser.eval("(a => a.scrollHeight <= a.clientHeight)(document.querySelector('aside'))"),
                  "%d px: the side panels need no scrolling" % width)
        check(browser.eval("(e => e.scrollWidth <= e.clientWidth)(document.getElementById('metrics-wrap'))"),
              "%d px: the metrics table is not cut at the side" % width)
        labels = browser.eval("window.stwoReport.labels()")
        cw, ch = browser.eval("(c => [c.width, c.height])(document.getElementById('map'))")
        check({l["text"] for l in labels} == want_labels,
              "%d px: the map labels every BS and every AGG by its own name: %s" % (width, [l["text"] for l in labels]))
        check(all(l["x"] >= 0 and l["y"] >= 0 and l["x"] + l["w"] <= cw and l["y"] + l["h"] <= ch for l in labels),
              "%d px: every map label lies inside the %d x %d canvas" % (width, cw, ch))
        clash = [(a["text"], b["text"]) for i, a in enumerate(labels) for b in labels[i + 1:] if overlaps(a, b)]
        check(clash == [], "%d px: no map label overlaps another: %s" % (width, clash))
        with open("report-%d.png" % width, "wb") as f:
            f.write(browser.screenshot())
    browser.call("Emulation.clearDeviceMetricsOverride")
