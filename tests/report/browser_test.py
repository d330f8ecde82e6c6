#!/usr/bin/python3
"""End-to-end test of `nusselt report`: render a tiny report, check that every file the
page references exists, that the page's numbers are results.json's, then open index.html
in headless Chromium and check that every image and plot loads with no script or console
error (the page writes its own check into #nusselt-check), and save a screenshot.

Exit status: 0 pass, 1 fail, 77 skip (no Chromium / no matplotlib)."""
import argparse
import html
import html.parser
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


class Refs(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs, self.imgs, self.cells, self.nums = [], 0, [], []
        self._cell = None
        self._num = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img":
            self.imgs += 1
        for k in ("src", "href"):
            if k in a and a[k] is not None:
                self.refs.append(a[k])
        if tag == "td" and "data-key" in a:
            self._cell = [a["data-key"], ""]
        if tag == "td" and "num" in (a.get("class") or "").split():
            self._num = ""

    def handle_data(self, data):
        if self._cell is not None:
            self._cell[1] += data
        if self._num is not None:
            self._num += data

    def handle_endtag(self, tag):
        if tag == "td" and self._cell is not None:
            self.cells.append(tuple(self._cell))
            self._cell = None
        if tag == "td" and self._num is not None:
            self.nums.append(self._num)
            self._num = None


def json_numbers(node, out):
    if isinstance(node, bool):
        return
    if isinstance(node, (int, float)):
        out.append(node)
    elif isinstance(node, dict):
        for v in node.values():
            json_numbers(v, out)
    elif isinstance(node, list):
        for v in node:
            json_numbers(v, out)


def check_numbers_in_json(cells, res, what):
    """Every number in a table cell of the page is a number of results.json as the page
    formats them (%.3g / %.4g, fixed decimals, percent, microseconds)."""
    values = []
    json_numbers(res, values)
    shown = set()
    for v in values:
        for scale in (1, 100, 1e6):
            x = v * scale
            for f in ("%.3g", "%.4g", "%.1f", "%.2f", "%.3f"):
                shown.add(f % x)
            if float(x).is_integer():
                shown.add("%d" % x)
    bad = []
    for text in cells:
        t = text.replace("\u00d7", "").replace("%", "").strip()
        if t.startswith("N"):
            t = t[1:]
        if not t or t == "n/a":
            continue
        if t not in shown:
            bad.append(text)
    if bad:
        fail("%s: numbers on the page that are not in results.json: %s" % (what, bad[:10]))
    print("%s: %d table numbers, all in results.json" % (what, len(cells)))


def chromium_args(chromium, profile):
    return [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
            "--no-first-run", "--disable-background-networking", "--disable-component-update",
            "--disable-sync", "--user-data-dir=" + profile, "--virtual-time-budget=5000"]


def run_report(cmd, folder, what):
    """Runs `nusselt report ...`; returns the page, its results.json and the parsed page."""
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(r.stdout, end="")
    if r.returncode != 0:
        fail("%s exited %d" % (what, r.returncode))
    with open(os.path.join(folder, "index.html"), encoding="utf-8") as f:
        page = f.read()
    with open(os.path.join(folder, "results.json")) as f:
        res = json.load(f)
    p = Refs()
    p.feed(page)
    return page, res, p


def browser_check(chromium, index, imgs, shot):
    """Headless Chromium: the page's own check (every image loads, no script or console
    error), then a screenshot."""
    profile = tempfile.mkdtemp(prefix="nusselt-chromium-")
    try:
        url = "file://" + index
        d = subprocess.run(chromium_args(chromium, profile) + ["--dump-dom", url],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=90)
        m = re.search(r'<div id="nusselt-check"[^>]*data-status="(\w+)"[^>]*>([^<]*)</div>', d.stdout)
        if not m:
            fail("no #nusselt-check in the DOM (page script did not run?)\n" + d.stderr[-2000:])
        status, detail = m.group(1), json.loads(m.group(2) or "{}")
        print("browser check: %s %s" % (status, detail))
        if status != "ok":
            fail("page check: %s" % detail)
        if detail.get("images") != imgs:
            fail("the browser saw %s images, the page has %d" % (detail.get("images"), imgs))
        s = subprocess.run(chromium_args(chromium, profile) +
                           ["--window-size=1280,2400", "--screenshot=" + shot, url],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=90)
        with open(shot, "rb") if os.path.exists(shot) else open(os.devnull, "rb") as f:
            head = f.read(8)
        if head != b"\x89PNG\r\n\x1a\n":
            fail("no screenshot\n" + s.stderr[-2000:])
        print("screenshot: %s" % shot)
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nusselt", required=True)
    ap.add_argument("--chromium", default="")
    ap.add_argument("--out", required=True)
    ap.add_argument("--scenes", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                    "..", "..", "scenes"))
    a = ap.parse_args()
    chromium = a.chromium if a.chromium and not a.chromium.endswith("NOTFOUND") else \
        shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("SKIP: no chromium (Debian package 'chromium')")
        return 77
    if subprocess.call(["/usr/bin/python3", "-c", "import matplotlib, numpy"]) != 0:
        print("SKIP: /usr/bin/python3 lacks matplotlib (Debian python3-matplotlib)")
        return 77

    out = os.path.abspath(a.out)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    report = os.path.join(out, "report")
    # Bad entries, reference or samplers: one error line naming the item, exit 2, nothing
    # rendered.
    for bad, word in ((["--entries", "cone:bogus"], "cone:bogus"),
                      (["--entries", "radial:all"], "cone entry"),
                      (["--reference", "radial:xx"], "radial:xx"),
                      (["--aa-samplers", "foo"], "foo"),
                      (["--suite", "a.xml"], "not both")):
        r = subprocess.run([a.nusselt, "report"] + bad + ["-q", "-o", report],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if r.returncode != 2 or word not in r.stderr or os.path.exists(report):
            fail("%s: exit %d, %r" % (bad, r.returncode, r.stderr))
    t0 = time.time()
    cmd = [a.nusselt, "report", "--width", "64", "--height", "48", "--spp-list", "1,2,4",
           "--ref-spp", "64", "--threads", "2", "-q", "-o", report]
    page, res, p = run_report(cmd, report, "nusselt report")
    print("report took %.1f s" % (time.time() - t0))
    index = os.path.join(report, "index.html")
    # Every local link and image exists.
    missing = []
    for ref in p.refs:
        if re.match(r"^(data:|#|https?:|mailto:)", ref):
            if ref.startswith("http"):
                missing.append("network resource " + ref)
            continue
        if not os.path.exists(os.path.join(report, ref.split("#")[0])):
            missing.append(ref)
    if missing:
        fail("broken references: %s" % missing[:10])
    if "http://" in page or "https://" in page:
        fail("the page names a network resource")
    # The table numbers are results.json's.
    ratios = {}
    for mode in ("equal_spp", "equal_time"):
        for r_ in res["results"]:
            for k in ("rmse_vs_cone", "efficiency_vs_cone"):
                ratios.setdefault(k, []).append("%.3g" % r_[mode][k])
    shown = {}
    for key, text in p.cells:
        shown.setdefault(key, []).append(text.replace("\u00d7", "").strip())
    for k, vals in ratios.items():
        if shown.get(k) != vals:
            fail("table column %s %s != results.json %s" % (k, shown.get(k), vals))
    for r_ in res["results"]:
        for mode in ("equal_spp", "equal_time"):
            if "%.4g" % r_[mode]["rmse"] not in page:
                fail("RMSE %s of %s/%s missing from the page" % (r_[mode]["rmse"], r_["key"], mode))
    check_numbers_in_json(p.nums, res, "report page")
    same = ["%.3g" % q["rmse_ratio"] for q in res["same_selection"]]
    if shown.get("same_selection_ratio", []) != same:
        fail("same-selection ratios %s != results.json %s" % (shown.get("same_selection_ratio"), same))
    # Every map x light selection x sampler of the default entries, cone first.
    combos = [(r_["strategy"], r_["selection"], r_["sampler"]) for r_ in res["results"]]
    want = [(m, s, x) for m, s in (("cone", "all"), ("cone", "uniform"), ("cone", "power"),
                                   ("parallel", "all"), ("radial", "all"), ("hybrid", "all"),
                                   ("parallel", "irradiance"), ("radial", "irradiance"),
                                   ("hybrid", "irradiance"))
            for x in ("independent", "stratified", "sobol")]
    # (selections added to the defaults later, e.g. bvh and tree, may sit between them)
    if combos[0][0] != "cone" or [c for c in combos if c in want] != want:
        fail("results are %s, expected %s in this order, cone first" % (combos, want))
    # The page says what is measured, names the baseline, and gives both equal-time
    # verdicts of every sampler with their ratios (also when projected sampling does not win).
    if "light transport only" not in page or not res["reference"]["pixel_centers"]:
        fail("the page does not say that the primary error is light transport only")
    if 'class="baseline"' not in page:
        fail("the page does not say which cone entry is the baseline")
    for v in res["equal_time_verdict"]:
        if 'data-sampler="%s"' % v["sampler"] not in page or \
                "%.3g&times; the cone's RMSE" % v["rmse_ratio"] not in page or \
                "against best cone %s" % v["best_cone"] not in page:
            fail("equal-time verdict for %s missing from the page" % v["sampler"])
        if v["best_cone"] != v["cone"] or not v["best_cone"].startswith("cone_"):
            fail("verdict %s: best_cone %s" % (v["sampler"], v["best_cone"]))
        print("equal time, %s: best %s, %.3gx best cone %s (%s)" % (
            v["sampler"], v["best_projected"], v["rmse_ratio"], v["best_cone"],
            "wins" if v["projected_wins"] else "does not win"))
    aa = [r_ for r_ in res["results"] if "antialiased" in r_]
    if not aa or any(r_["sampler"] != "sobol" for r_ in aa):
        fail("the anti-aliased table should hold the sobol entries: %s" % [r_["key"] for r_ in aa])
    for r_ in aa:
        if "%.4g" % r_["antialiased"]["rmse"] not in page:
            fail("anti-aliased (secondary) RMSE of %s missing from the page" % r_["key"])
    for f in res["findings"]:
        if html.escape(f["text"], quote=False) not in page:
            fail("finding %s missing from the page" % f["name"])
    if res["plots"] and res.get("cone_variance_png") not in p.refs:
        fail("the cone-variance figure is not on the page")
    for g in res["regions"]:
        for r_ in res["results"]:
            if "%.4g" % r_["equal_time"]["regions"][g["name"]]["rmse"] not in page:
                fail("region %s RMSE of %s missing from the page" % (g["name"], r_["key"]))

    browser_check(chromium, index, p.imgs, os.path.join(out, "screenshot.png"))

    # Several scenes: a report per scene and the suite's page with the summary.
    suite = os.path.join(out, "suite")
    scenes = [os.path.join(a.scenes, "suite", n + ".xml") for n in ("mis_plates", "studio")]
    cmd = [a.nusselt, "report"] + scenes + [
        "--width", "48", "--spp-list", "1,2", "--ref-spp", "32", "--no-antialiased",
        "--threads", "2", "-q", "-o", suite]
    spage, sres, sp = run_report(cmd, suite, "nusselt report SCENE SCENE")
    sindex = os.path.join(suite, "index.html")
    for ref in sp.refs:
        if not re.match(r"^(data:|#)", ref) and not os.path.exists(os.path.join(suite, ref)):
            fail("suite page: broken reference %s" % ref)
    names = [x["name"] for x in sres["scenes"]]
    if names != ["mis_plates", "studio"]:
        fail("suite scenes %s" % names)
    rows = [(x["scene"], x["sampler"]) for x in sres["summary"]]
    if rows != [(n, x) for n in names for x in ("independent", "stratified", "sobol")]:
        fail("suite summary rows %s" % rows)
    sshown = [t.replace("\u00d7", "").strip() for k, t in sp.cells if k == "suite_ratio"]
    if sshown != ["%.3g" % x["rmse_ratio"] for x in sres["summary"]]:
        fail("suite summary ratios %s != results.json" % sshown)
    for x in sres["scenes"]:
        if not os.path.exists(os.path.join(suite, x["index"])):
            fail("no page for scene %s" % x["name"])
        for r_ in x["results"]["results"]:
            if "%.4g" % r_["equal_time"]["rmse"] not in spage:
                fail("suite page lacks %s/%s's equal-time RMSE" % (x["name"], r_["key"]))
        for q in x["results"]["same_selection"]:
            if "%.3g" % q["rmse_ratio"] not in spage:
                fail("suite page lacks %s/%s's same-selection ratio" % (x["name"], q["key"]))
    check_numbers_in_json(sp.nums, sres, "suite page")
    browser_check(chromium, sindex, sp.imgs, os.path.join(out, "screenshot_suite.png"))
    print("PASS (%.1f s)" % (time.time() - t0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
