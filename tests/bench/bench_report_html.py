#!/usr/bin/env python3
"""How long headless Chromium needs to draw a report.html, in real time, and how big the page is.

usage: bench_report_html.py PAGE [REPS]

Per repetition a fresh headless Chromium (the flags of tests/report/check_report_html.py, window
1400x3000, no virtual time) is driven over its DevTools pipe (--remote-debugging-pipe: JSON messages on
fds 3 and 4, no extra package): it navigates to PAGE and polls, every 20 ms, until the page's ready flag
(data-vsing-ready on <html>, set when every Plotly.newPlot promise resolved) is set. Printed: the wall
time from the navigation to the flag, the page's own milliseconds from navigation start to the flag
(#vsing-status data-ms; "-" for pages written before that attribute existed), and the wall time of a
1400x3000 screenshot afterwards. Pages without the flag count as drawn once their plot containers stop
changing for 1 s (that second subtracted). The CPU seconds of the browser's process tree (the browser and
every descendant, renderer and GPU processes, read from /proc before it closes) less those of a browser that only opens
about:blank are the load-independent figure on a shared machine. Prints the medians. A measurement, not a test: tests never
check timing.
"""
import fcntl
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

FLAGS = ["--headless", "--no-sandbox", "--disable-dev-shm-usage", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-extensions", "--mute-audio", "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9",
         "--window-size=1400,3000", "--hide-scrollbars", "--remote-debugging-pipe"]


class Browser:
    def __init__(self, exe, profile):
        def high(fd):  # above 10, so that the dup2 onto 3 and 4 in the child never overwrites its source
            h = fcntl.fcntl(fd, fcntl.F_DUPFD, 10)
            os.close(fd)
            return h
        r_in, self.w = map(high, os.pipe())   # we write commands: chromium reads fd 3
        self.r, w_out = map(high, os.pipe())  # chromium writes replies on fd 4
        self.p = subprocess.Popen([exe] + FLAGS + ["--user-data-dir=" + profile, "about:blank"], stdout=subprocess.DEVNULL,
                                  stderr=open(os.environ.get("BENCH_LOG", os.devnull), "w"), close_fds=False,
                                  preexec_fn=lambda: (os.dup2(r_in, 3), os.dup2(w_out, 4), os.close(self.w), os.close(self.r)))
        os.close(r_in)
        os.close(w_out)
        self.buf, self.next_id, self.session = b"", 0, None

    def call(self, method, params=None, session=True):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            msg["sessionId"] = self.session
        os.write(self.w, json.dumps(msg).encode() + b"\0")
        while True:
            while b"\0" not in self.buf:
                chunk = os.read(self.r, 1 << 20)
                if not chunk:
                    raise RuntimeError("chromium closed the DevTools pipe")
                self.buf += chunk
            line, self.buf = self.buf.split(b"\0", 1)
            m = json.loads(line)
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError("%s: %s" % (method, m["error"]))
                return m.get("result", {})

    def evaluate(self, expr):
        return self.call("Runtime.evaluate", {"expression": expr, "returnByValue": True})["result"].get("value")

    def tree_cpu(self):
        """CPU seconds (user + sys, with reaped children) of the browser and all its live descendants."""
        stats = {}
        for d in os.listdir("/proc"):
            if d.isdigit():
                try:
                    with open("/proc/%s/stat" % d) as f:
                        f_ = f.read().rsplit(")", 1)[1].split()
                    stats[int(d)] = (int(f_[1]), sum(int(x) for x in f_[11:15]))
                except (OSError, IndexError, ValueError):
                    pass
        inside, total = {self.p.pid}, 0
        changed = True
        while changed:
            changed = False
            for pid, (ppid, _) in stats.items():
                if ppid in inside and pid not in inside:
                    inside.add(pid)
                    changed = True
        for pid in inside:
            total += stats.get(pid, (0, 0))[1]
        return total / os.sysconf("SC_CLK_TCK")

    def close(self):
        self.cpu = self.tree_cpu()
        try:
            self.call("Browser.close", session=False)
        except (RuntimeError, OSError):
            pass
        self.p.wait(timeout=30)


def blank(exe, tmp):
    """CPU seconds of a browser that opens about:blank and closes: its start-up, to subtract."""
    b = Browser(exe, tempfile.mkdtemp(dir=tmp))
    try:
        tid = b.call("Target.createTarget", {"url": "about:blank"}, session=False)["targetId"]
        b.session = b.call("Target.attachToTarget", {"targetId": tid, "flatten": True}, session=False)["sessionId"]
        b.evaluate("1")
    finally:
        b.close()
    return b.cpu


def one(exe, url, tmp):
    b = Browser(exe, tempfile.mkdtemp(dir=tmp))
    try:
        tid = b.call("Target.createTarget", {"url": "about:blank"}, session=False)["targetId"]
        b.session = b.call("Target.attachToTarget", {"targetId": tid, "flatten": True}, session=False)["sessionId"]
        b.call("Page.enable")
        t0 = time.perf_counter()
        b.call("Page.navigate", {"url": url})
        last, since, flag = None, time.perf_counter(), False
        while time.perf_counter() - t0 < 300:
            st = b.evaluate("[document.documentElement.getAttribute('data-vsing-ready'), "
                            "document.querySelectorAll('.plot-container').length, "
                            "(document.getElementById('vsing-status') || {getAttribute: function () { return null; }}).getAttribute('data-ms')]")
            now = time.perf_counter()
            if st and st[0] == "1":
                drawn, flag = now - t0, True
                break
            if st and st[1] and st[1] != last:
                last, since = st[1], now
            elif st and st[1] and now - since > 1.0 and b.evaluate("document.readyState") == "complete":
                drawn = since - t0
                break
            time.sleep(0.02)
        else:
            raise RuntimeError("the page was not drawn within 300 s")
        t1 = time.perf_counter()
        b.call("Page.captureScreenshot", {"format": "png"})
        shot = time.perf_counter() - t1
    finally:
        b.close()
    return drawn, (st[2] if flag else None), st[1], shot, b.cpu


def main(argv):
    if not argv or len(argv) > 2:
        print(__doc__)
        return 2
    page, reps = os.path.abspath(argv[0]), int(argv[1]) if len(argv) > 1 else 3
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        print("bench_report_html: no chromium binary")
        return 1
    print("page: %s, %.2f MB" % (page, os.path.getsize(page) / 1e6))
    drawn, own, shots, cpus = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(reps):
            c0 = blank(exe, tmp)
            d, ms, plots, s, c = one(exe, "file://" + page, tmp)
            drawn.append(d)
            shots.append(s)
            cpus.append(c - c0)
            if ms is not None:
                own.append(int(ms))
            print("drawn %.2f s (page's own count %s ms), %s plot containers, screenshot %.2f s, browser CPU %.2f s "
                  "(%.2f s more than about:blank)" % (d, ms or "-", plots, s, c, c - c0))
    print("median: drawn %.2f s, page's own %s ms, screenshot %.2f s, CPU over about:blank %.2f s (%d runs; load %s on %d cores)" % (
        statistics.median(drawn), "%.0f" % statistics.median(own) if own else "-", statistics.median(shots), statistics.median(cpus), reps,
        " ".join(open("/proc/loadavg").read().split()[:3]), os.cpu_count()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
