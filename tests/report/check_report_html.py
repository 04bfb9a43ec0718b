#!/usr/bin/env python3
"""Opens a run's report.html in headless Chromium, offline, and checks that it works in a real browser.

usage: check_report_html.py RUN_DIR EXPECTED_PLOTS

Checks: the page is under 20 MB and references nothing outside itself (no src/href/url()/@import to
http(s)); Chromium, with every host name unresolvable, renders EXPECTED_PLOTS plotly figures (the DOM
holds that many `plot-container plotly` elements), the page's ready flag is set with no JavaScript error
and no external request (the page lists performance resource entries), and a screenshot is not blank.
Exit 77 (ctest: skipped) only when no chromium binary is installed.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-dev-shm-usage", "--use-angle=swiftshader",
                  "--enable-unsafe-swiftshader", "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--disable-extensions", "--mute-audio",
                  # offline: every host name fails to resolve, so a request to the network cannot succeed
                  "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9"]


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def chromium(args, profile, timeout=400):
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    cmd = [exe] + CHROMIUM_FLAGS + ["--user-data-dir=" + profile] + args
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout)
    return r


def main(argv):
    if len(argv) != 2:
        print(__doc__)
        return 2
    run_dir, expected = argv[0], int(argv[1])
    if not (shutil.which("chromium") or shutil.which("chromium-browser")):
        print("SKIP: no chromium binary (Debian package chromium): the browser test cannot run")
        return 77
    page = os.path.join(run_dir, "report.html")
    if not os.path.exists(page):
        fail(page + ": missing (vsing run should write it)")
    size = os.path.getsize(page)
    print("report.html: %.1f MB" % (size / 1e6))
    if size >= 20e6:
        fail("report.html is %.1f MB, expected < 20 MB for the default run" % (size / 1e6))
    text = open(page, encoding="utf-8").read()
    # The inlined plotly.js (the largest script) names URLs in its comments and in map attributions that a
    # page without maps never fetches; the page's own markup and scripts are checked here, and the browser
    # run below checks that nothing at all is fetched.
    scripts = re.findall(r"<script>(.*?)</script>", text, re.S)
    if not scripts or "plotly.js" not in max(scripts, key=len)[:2000].lower():
        fail("report.html does not inline plotly.js")
    own = text.replace(max(scripts, key=len), "")
    # Nothing the browser would load from outside: attributes, CSS url() and @import. (plotly.js's own
    # comments and the SVG namespace string contain URLs that are never fetched; the browser run below
    # checks that nothing is.)
    external = re.findall(r"""(?:\bsrc|\bhref)\s*=\s*["']?\s*(?:https?:)?//[^"' >]+|url\(\s*["']?(?:https?:)?//[^)]+\)|@import\s+["']?(?:url\()?(?:https?:)?//""", own, re.I)
    if external:
        fail("report.html references external resources: %s" % external[:5])
    planned = len(re.findall(r'class="vsing-plot"', text))
    if planned != expected:
        fail("report.html holds %d plot divs, expected %d" % (planned, expected))

    with tempfile.TemporaryDirectory() as tmp:
        url = "file://" + os.path.abspath(page)
        r = chromium(["--virtual-time-budget=20000", "--window-size=1280,2400", "--dump-dom", url], os.path.join(tmp, "p1"))
        dom = r.stdout.decode("utf-8", "replace")
        if r.returncode != 0 or not dom:
            fail("chromium --dump-dom failed (exit %d): %s" % (r.returncode, r.stderr.decode()[-2000:]))
        errors = re.search(r'<div id="vsing-errors">(.*?)</div>', dom, re.S)
        if errors is None:
            fail("the DOM has no #vsing-errors element")
        if errors.group(1).strip():
            fail("JavaScript error in the page: " + errors.group(1).strip()[:2000])
        rendered = dom.count('class="plot-container plotly"')
        print("rendered plot containers: %d (expected %d)" % (rendered, expected))
        if rendered != expected:
            fail("%d plotly figures rendered, expected %d" % (rendered, expected))
        if 'data-vsing-ready="1"' not in dom:
            fail("the ready flag (every Plotly.newPlot promise resolved) is not set")
        st = re.search(r'id="vsing-status" data-rendered="(\d+)" data-external="(\d+)"', dom)
        if not st or int(st.group(1)) != expected:
            fail("#vsing-status does not report %d rendered plots: %s" % (expected, st.group(0) if st else "missing"))
        if int(st.group(2)) != 0:
            fail("the page made %s external request(s)" % st.group(2))

        shot = os.path.join(tmp, "shot.png")
        r = chromium(["--virtual-time-budget=20000", "--window-size=1280,1600", "--hide-scrollbars", "--screenshot=" + shot, url],
                     os.path.join(tmp, "p2"))
        if not os.path.exists(shot):
            fail("chromium --screenshot wrote no file (exit %d): %s" % (r.returncode, r.stderr.decode()[-2000:]))
        keep = os.environ.get("VSING_KEEP_SCREENSHOT")
        if keep:
            shutil.copy(shot, keep)
        import matplotlib.image as mpimg
        import numpy as np

        img = mpimg.imread(shot)[..., :3]
        grey = img.mean(axis=2)
        nonwhite = float((grey < 0.95).mean())
        colourful = float((img.max(axis=2) - img.min(axis=2) > 0.25).mean())
        print("screenshot %dx%d: grey std %.3f, non-white %.1f %%, saturated %.1f %%" % (img.shape[1], img.shape[0], grey.std(), 100 * nonwhite, 100 * colourful))
        # A blank or text-only page is < 1 % saturated; the scene's colour bar and heat maps alone exceed 5 %.
        if grey.std() < 0.05 or nonwhite < 0.05 or colourful < 0.05:
            fail("the screenshot looks blank (std %.3f, non-white %.3f, saturated %.3f)" % (grey.std(), nonwhite, colourful))
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
