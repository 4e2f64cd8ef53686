#!/usr/bin/env python3
"""The report's interactive charts as a real browser drew them: headless Chromium's DOM after
the page's scripts ran, and its console. Every chart must have drawn an SVG with the marks its
figure's data file (figures/*.json) calls for, one point per trial and so on, and the page
must have written nothing to the console (no error, no warning). For `report`'s page and for
`reproduce`'s.

    report_charts_check.py PAGE FIGURES_DIR
"""
import json
import os
import re
import subprocess
import sys


def chart(dom, name):
    start = dom.find('id="chart-%s"' % name)
    if start < 0:
        return None
    end = dom.find('id="chart-', start + 1)
    return dom[start:end if end > 0 else len(dom)]


def count(segment, layer, role):
    """Items of one layer's marks (aria-roledescription names the item's mark type), over
    every group of that layer (a line chart has one group per series)."""
    n = 0
    for m in re.finditer(r'<g class="mark-[a-z]+ role-mark %s"[^>]*>' % re.escape(layer), segment):
        depth = 1
        for tag in re.finditer(r'<(/?)g\b|aria-roledescription="([^"]+)"', segment[m.end():]):
            if tag.group(1) == "/":
                depth -= 1
                if depth == 0:
                    break
            elif tag.group(2) is None:
                depth += 1
            elif tag.group(2) == role:
                n += 1
    return n


def expected(name, d):
    """(layer, mark role, how many) a figure's data calls for; layer None: anywhere in the chart."""
    cells = lambda panels, key: sum(len(row) for p in panels for row in p[key])
    if name == "learning_curve":
        return "layer_0_marks", "point", len(d["trials"])
    if name == "measured_vs_predicted":
        return "layer_0_marks", "point", len(d["points"])
    if name == "curvature_fields":
        return None, "rect mark", cells(d["panels"], "curvature")
    if name == "trajectory":
        return "layer_0_marks", "line mark", len(d["traces"])
    if name == "fig5_efficiency":
        return None, "bar", sum(len(p["bars"]) for p in d["panels"])
    if name.startswith("fig6_curvature"):
        return None, "rect mark", cells(d["panels"], "curvature")
    if name.startswith("fig7_snapshots"):
        return None, "line mark", sum(len(s["snapshots"]) for s in d["swimmers"])
    if name == "fig3_connection":
        return None, "rect mark", sum(len(row) for k in ("connection_x", "forward_speed_made",
                                                          "displacement_gradient") for row in d[k])
    return None


def main():
    page, figures = os.path.abspath(sys.argv[1]), sys.argv[2]
    r = subprocess.run(["chromium", "--headless", "--no-sandbox", "--disable-gpu",
                        "--virtual-time-budget=20000", "--enable-logging=stderr", "--v=0",
                        "--dump-dom", "file://" + page], capture_output=True, text=True,
                       timeout=180, check=False)
    dom = r.stdout
    fail = ["console: " + l for l in r.stderr.splitlines() if ":CONSOLE" in l]
    names = sorted(f[:-4] for f in os.listdir(figures)
                   if f.endswith(".png") and os.path.exists(os.path.join(figures, f[:-4] + ".json")))
    if not names:
        fail.append("no figure data in " + figures)
    for name in names:
        want = expected(name, json.load(open(os.path.join(figures, name + ".json"))))
        if want is None:
            fail.append("%s: a figure the check does not know" % name)
            continue
        layer, role, n = want
        seg = chart(dom, name)
        if seg is None or "<svg" not in seg:
            fail.append("%s: no chart drawn" % name)
            continue
        got = seg.count('aria-roledescription="%s"' % role) if layer is None else count(seg, layer, role)
        print("%s: %d %s marks (the data: %d)" % (name, got, role, n))
        if got != n:
            fail.append("%s: %d %s marks, the data has %d" % (name, got, role, n))
        if ">this chart failed to draw" in seg:
            fail.append("%s: the page says the chart failed" % name)
    print("\n".join(fail) if fail else "PASS: every chart drawn, the console quiet")
    return 1 if fail else 0


if __name__ == "__main__":
    sys.exit(main())
