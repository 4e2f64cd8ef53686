#!/usr/bin/env python3
"""One viewer of the operator page without a browser: the requests the page makes (state.json
five times a second; the live view, /frames.mjpg, one answer carrying every next frame), each
on its own connection, for SECONDS. Prints the frames received per second. What the rig serves
to a page on another machine, without the cost of a browser on this one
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


def parts(response):
    """(frame number, JPEG bytes) of each part of a live view, as they arrive."""
    buf = b""
    while True:
        head_end = buf.find(b"\r\n\r\n")
        if head_end < 0:
            more = response.read1(65536)
            if not more:
                return
            buf += more
            continue
        head = dict(line.split(": ", 1) for line in buf[:head_end].decode("latin-1").split("\r\n")[1:])
        length = int(head["Content-Length"])
        while len(buf) < head_end + 4 + length + 2:
            more = response.read1(65536)
            if not more:
                return
            buf += more
        yield int(head["X-Frame"]), buf[head_end + 4:head_end + 4 + length]
        buf = buf[head_end + 4 + length + 2:]


def frames():
    seen, first, last = 0, None, -1
    while time.monotonic() < end:
        c = http.client.HTTPConnection(host, int(port), timeout=5)
        c.request("GET", "/frames.mjpg")
        r = c.getresponse()
        if r.status != 200:
            c.close()
            time.sleep(0.5)
            continue
        for number, jpeg in parts(r):
            if number <= last or not jpeg.startswith(b"\xff\xd8"):
                raise SystemExit("live view: frame %d after %d, or no JPEG" % (number, last))
            last = number
            if first is None:
                first = time.monotonic()  # counted from the first frame, as the page is from its load
            else:
                seen += 1
            if time.monotonic() >= end:
                break
        c.close()
    return seen / max(time.monotonic() - first, 1e-9) if first else 0.0


state = threading.Thread(target=poll_state, daemon=True)
state.start()
rate = frames()
stop.set()
print("%.1f" % rate)
