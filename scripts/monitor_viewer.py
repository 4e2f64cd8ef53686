#!/usr/bin/env python3
"""One viewer of the operator page without a browser: the requests the page makes (state.json
five times a second; each next camera frame as soon as the last one arrived, frame.jpg?after=N),
over one keep-alive connection each, for SECONDS. Prints the distinct frames received per second.
What the rig serves to a page on another machine, without the cost of a browser on this one
(scripts/bench-monitor.sh ... http).
Usage: monitor_viewer.py HOST:PORT SECONDS"""
import http.client
import sys
import threading
import time

host, port = sys.argv[1].rsplit(":", 1)
seconds = float(sys.argv[2])
end = time.monotonic() + seconds
stop = threading.Event()


def poll_state():
    c = http.client.HTTPConnection(host, int(port), timeout=5)
    while not stop.is_set():
        c.request("GET", "/state.json")
        c.getresponse().read()
        stop.wait(0.2)


def frames():
    c = http.client.HTTPConnection(host, int(port), timeout=5)
    after, seen, first = -1, 0, None
    while time.monotonic() < end:
        c.request("GET", "/frame.jpg" if after < 0 else "/frame.jpg?after=%d" % after)
        r = c.getresponse()
        body = r.read()
        if r.status != 200 or not body:
            continue
        after = int(r.getheader("X-Frame"))
        if first is None:
            first = time.monotonic()  # counted from the first frame, as the page is from its load
        else:
            seen += 1
    return seen / max(time.monotonic() - first, 1e-9) if first else 0.0


state = threading.Thread(target=poll_state, daemon=True)
state.start()
rate = frames()
stop.set()
print("%.1f" % rate)
