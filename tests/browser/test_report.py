#!/usr/bin/python3
"""Browser tests of `stwo report` in Debian's headless Chromium (docs/FORMATS.md):
the default scenario's N = 200 report (vanilla and stwo) loads from file://
without console errors or network requests, setTime moves UAVs to the pixels
their paths give, clicking and selecting a UAV shows it, the map is not blank;
the first view shows the busiest step and a fleet panel; the link-load chart
has a legend naming every link in colours of its own; the metrics carry the
CLI's labels and units; nothing is cut off at 900 and 1400 px wide (screenshots
report-900.png, report-1400.png land in WORK_DIR); a scenario whose names
carry markup shows them as text and runs none of it.

    test_report.py STWO_BINARY WORK_DIR
"""
import io
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cdp import Browser  # noqa: E402
from test_report_layout import test_first_view, test_link_legend, test_metric_labels, test_nothing_clipped  # noqa

EVIL = "</script><img src=x onerror=alert(1)>"
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def stwo(*args):
    r = subprocess.run([STWO, *args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("stwo %s failed: %s" % (" ".join(args), r.stderr))
    return r


def open_report(browser, path):
    browser.navigate("file://" + os.path.abspath(path))
    deadline = time.time() + 30
    while not browser.eval("!!(window.stwoReport && window.stwoReport.ready)"):
        if time.time() > deadline:
            raise TimeoutError("window.stwoReport.ready never became true")
        time.sleep(0.05)


def expected_pixel(view, result, k, t):
    u = result["uavs"][k]
    s = t - u["departure"]
    if s < 0 or s >= len(u["path"]):
        return None
    res = result["scenario"]["grid"]["resolution_m"]
    x, y = u["path"][s][0] * res, u["path"][s][1] * res
    return [view["offsetX"] + x * view["scale"], view["offsetY"] + (view["worldHeight"] - y) * view["scale"]]


def pixel_rgb(browser, x, y):
    return browser.eval("Array.from(document.getElementById('map').getContext('2d')"
                        ".getImageData(%d, %d, 1, 1).data.slice(0, 3))" % (int(x), int(y)))


def test_default_report(browser):
    stwo("plan", "--method", "vanilla", "--uavs", "200", "--no-timing", "--out", "vanilla.json")
    stwo("plan", "--method", "stwo", "--uavs", "200", "--no-timing", "--out", "stwo.json")
    stwo("report", "vanilla.json", "stwo.json", "--out", "report.html")
    results = {m: json.load(open(m + ".json")) for m in ("vanilla", "stwo")}
    t0 = time.time()
    open_report(browser, "report.html")
    print("     report of 2 x 200 UAVs ready in %.2f s" % (time.time() - t0))
    test_first_view(browser, check, results["vanilla"])
    check(browser.eval("window.stwoReport.methods") == ["vanilla", "stwo"], "methods lists both results")
    check(browser.eval("window.stwoReport.uavIds") == [u["id"] for u in results["stwo"]["uavs"]], "uavIds")
    check(browser.eval("window.stwoReport.setMethod('stwo')") is True, "setMethod('stwo')")
    steps = len(results["stwo"]["links"][0]["load_gbps"])
    check(browser.eval("window.stwoReport.steps") == steps, "steps = T_end + 1 = %d" % steps)
    check(len(browser.eval("Array.from(document.querySelectorAll('#metrics tr:first-child th'), e => e.textContent)"))
          == 3, "metrics table: one column per method")

    browser.eval("document.getElementById('trails').value = 'none'; document.getElementById('follow').checked = false")
    bs_colours = browser.eval("Array.from(document.querySelectorAll('#legend .swatch'), e => getComputedStyle(e)"
                              ".backgroundColor)")
    uav_rgbs = {tuple(int(v) for v in c[4:-1].split(",")) for c in bs_colours[:-1]}
    result = results["stwo"]
    moved = 0
    for k in (0, 57, 123, 199):
        u = result["uavs"][k]
        arrival = u["arrival"]
        for t in sorted({u["departure"], (u["departure"] + arrival) // 2, arrival, arrival + 1}):
            if t >= steps:
                continue
            browser.eval("window.stwoReport.setTime(%d)" % t)
            view = browser.eval("window.stwoReport.view()")
            want = expected_pixel(view, result, k, t)
            got = browser.eval("window.stwoReport.uavPixel(%d)" % u["id"])
            if want is None:
                check(got is None, "UAV %d at t = %d (after arrival): uavPixel is null" % (u["id"], t))
                continue
            close = got is not None and abs(got[0] - want[0]) < 0.01 and abs(got[1] - want[1]) < 0.01
            check(close, "UAV %d at t = %d: uavPixel %s = path's pixel %s" % (u["id"], t, got, want))
            rgb = tuple(pixel_rgb(browser, want[0], want[1]))
            check(rgb in uav_rgbs, "UAV %d at t = %d: a UAV dot is drawn at that pixel (%s)" % (u["id"], t, rgb))
            moved += 1
    check(moved >= 8, "positions checked at %d (UAV, time) pairs" % moved)

    target = result["uavs"][42]
    browser.eval("window.stwoReport.setTime(%d)" % (target["departure"] + 5))
    check(browser.eval("window.stwoReport.selectUav(%d)" % target["id"]) is True, "selectUav")
    check(browser.eval("window.stwoReport.selectedUav()") == target["id"], "selectedUav() returns it")
    check(browser.eval("document.getElementById('selected-id').textContent") == str(target["id"]),
          "the selected UAV's id is shown")
    check("served by" in browser.eval("document.getElementById('uav-info').textContent"),
          "its serving BS is shown")
    browser.eval("(e => { e.value = '%d'; e.dispatchEvent(new Event('change')); })(document.getElementById('search'))"
                 % result["uavs"][3]["id"])
    check(browser.eval("document.getElementById('selected-id').textContent") == str(result["uavs"][3]["id"]),
          "typing an id in the search box selects that UAV")
    chart = browser.eval("(r => [r.left, r.top, r.width, r.height])(document.getElementById('load-chart')"
                         ".getBoundingClientRect())")
    browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=chart[0] + chart[2] / 2, y=chart[1] + chart[3] / 2)
    hover = browser.eval("document.getElementById('load-hover').textContent")
    check(hover.startswith("t = ") and any(l["name"] + ": " in hover for l in result["scenario"]["links"]),
          "hovering the link-load chart shows the values: %r" % hover.split("\n")[:2])
    # A real click on another UAV selects a UAV drawn under the mouse.
    other = result["uavs"][7]
    browser.eval("window.stwoReport.setTime(%d)" % (other["departure"] + 3))
    x, y = browser.eval("window.stwoReport.uavPixel(%d)" % other["id"])
    rect = browser.eval("(r => [r.left, r.top])(document.getElementById('map').getBoundingClientRect())")
    dpr = browser.eval("window.devicePixelRatio")
    browser.click(rect[0] + x / dpr, rect[1] + y / dpr)
    picked = browser.eval("window.stwoReport.selectedUav()")
    picked_px = browser.eval("window.stwoReport.uavPixel(%s)" % json.dumps(picked))
    check(picked is not None and picked_px is not None and abs(picked_px[0] - x) < 10 and abs(picked_px[1] - y) < 10,
          "clicking UAV %d on the map selects a UAV there (%s)" % (other["id"], picked))

    # Wheel zoom around the map's centre: the scale grows, UAVs stay on their path's pixels.
    u = result["uavs"][11]
    browser.eval("window.stwoReport.setTime(%d)" % (u["departure"] + 2))
    before = browser.eval("window.stwoReport.view()")
    map_rect = browser.eval("(r => [r.left, r.top, r.width, r.height])(document.getElementById('map')"
                            ".getBoundingClientRect())")
    browser.call("Input.dispatchMouseEvent", type="mouseWheel", x=map_rect[0] + map_rect[2] / 2,
                 y=map_rect[1] + map_rect[3] / 2, deltaX=0, deltaY=-400)
    after = browser.eval("window.stwoReport.view()")
    want = expected_pixel(after, result, 11, u["departure"] + 2)
    got = browser.eval("window.stwoReport.uavPixel(%d)" % u["id"])
    check(after["scale"] > before["scale"] * 1.5 and abs(got[0] - want[0]) < 0.01 and abs(got[1] - want[1]) < 0.01,
          "wheel zooms in (scale %.3f -> %.3f) and UAVs follow the transform" % (before["scale"], after["scale"]))
    browser.eval("document.getElementById('fit').click()")
    check(abs(browser.eval("window.stwoReport.view()")["scale"] - before["scale"]) < 1e-9, "fit restores the view")
    # Play advances time; pause stops it.
    browser.eval("window.stwoReport.setTime(0); document.getElementById('speed').value = '50';"
                 "document.getElementById('play').click()")
    time.sleep(1.0)
    browser.eval("document.getElementById('play').click()")
    t_paused = browser.eval("window.stwoReport.time()")
    time.sleep(0.3)
    check(t_paused > 5 and browser.eval("window.stwoReport.time()") == t_paused,
          "play advances time (to t = %d in 1 s at 50 steps/s), pause holds it" % t_paused)

    browser.eval("document.getElementById('trails').value = 'all'; window.stwoReport.setTime(0)")
    t0 = time.time()
    for t in range(0, steps, 4):
        browser.eval("window.stwoReport.setTime(%d)" % t)
    per_frame = (time.time() - t0) / len(range(0, steps, 4)) * 1000
    print("     setTime with trails, 200 UAVs: %.1f ms per call (incl. DevTools round trip)" % per_frame)
    browser.eval("window.stwoReport.setTime(%d)" % (steps // 3))
    from PIL import Image
    shot = Image.open(io.BytesIO(browser.screenshot())).convert("RGB")
    colours = len(set(shot.getdata()))
    check(colours > 200, "screenshot is not blank: %d distinct colours" % colours)
    test_link_legend(browser, check, result["scenario"])
    test_metric_labels(browser, check, stwo, results)
    test_nothing_clipped(browser, check, result["scenario"])
    check(browser.errors() == [], "no console error: %s" % browser.errors())
    page_url = "file://" + os.path.abspath("report.html")
    extra = [u for u in browser.requests() if u != page_url]
    check(extra == [], "no network request besides the page itself: %s" % extra)


def test_hostile_names(browser):
    stwo("scenario", "--uavs", "12", "--out", "base.json")
    s = json.load(open("base.json"))
    s["name"] = EVIL
    for i, b in enumerate(s["buildings"]):
        b["name"] = EVIL + " B%d" % i
    renamed = {l["name"]: EVIL + " <!-- L%d &amp; \u2028" % i for i, l in enumerate(s["links"])}
    for l in s["links"]:
        l["name"] = renamed[l["name"]]
    for i, b in enumerate(s["base_stations"]):
        b["name"] = EVIL + " BS%d" % i
        b["backhaul"] = [renamed[n] for n in b["backhaul"]]
    json.dump(s, open("evil.json", "w"))
    stwo("plan", "--scenario", "evil.json", "--method", "stwo", "--out", "evil-result.json")
    stwo("report", "evil-result.json", "--out", "evil.html")
    html = open("evil.html", encoding="utf-8").read()
    check(EVIL not in html and "<!-- L" not in html, "the names appear in the file only escaped")
    before = len(browser.events)
    open_report(browser, "evil.html")
    check(browser.dialogs() == [], "no dialog opened (no injected code ran)")
    check(browser.eval("document.querySelectorAll('img').length") == 0, "no injected img element")
    check(browser.eval("document.querySelectorAll('script').length") == 2, "no extra script element")
    check(browser.eval("document.getElementById('scenario-name').textContent") == EVIL, "scenario name shown as text")
    legend = browser.eval("document.getElementById('legend').textContent")
    check(EVIL + " BS0" in legend, "BS names shown as text")
    del browser.events[:before]
    check(browser.errors() == [], "no console error: %s" % browser.errors())
    page_url = "file://" + os.path.abspath("evil.html")
    check([u for u in browser.requests() if u != page_url] == [], "no network request (img src=x not fetched)")


if __name__ == "__main__":
    STWO = os.path.abspath(sys.argv[1])
    os.makedirs(sys.argv[2], exist_ok=True)
    os.chdir(sys.argv[2])
    browser = Browser()
    try:
        test_default_report(browser)
        browser.events.clear()
        test_hostile_names(browser)
    finally:
        browser.close()
    print("%d failed" % len(failures))
    sys.exit(1 if failures else 0)
