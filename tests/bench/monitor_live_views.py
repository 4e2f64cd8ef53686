#!/usr/bin/env python3
"""The live view's limit: MAX pages may follow /frames.mjpg at once, each gets frames whose
numbers rise; one more is refused (503, counted) and the state and the e-stop's route stay
served while they follow (each live view holds a server thread); once they go, a new one is
served again. Usage: monitor_live_views.py HOST PORT MAX"""
import re
import socket
import sys
import time

host, port, most = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])


def follow():
    s = socket.create_connection((host, port), timeout=5)
    s.sendall(b"GET /frames.mjpg HTTP/1.1\r\nHost: x\r\n\r\n")
    return s


def status_and_frames(s, want):
    """The answer's status line and the frame numbers of its first `want` parts."""
    buf = b""
    while b"\r\n\r\n" not in buf:
        buf += s.recv(65536)
    status = buf.split(b"\r\n", 1)[0].decode("latin-1")
    if " 200 " not in status:
        return status, []
    numbers = []
    deadline = time.monotonic() + 5
    while len(numbers) < want and time.monotonic() < deadline:
        buf += s.recv(65536)
        numbers = [int(n) for n in re.findall(rb"\r\nX-Frame: (\d+)\r\n", buf)]
    return status, numbers


def state_served():
    with socket.create_connection((host, port), timeout=3) as s:
        s.sendall(b"GET /state.json HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
        return s.recv(64).startswith(b"HTTP/1.1 200")


failed = 0
views = [follow() for _ in range(most)]
for i, v in enumerate(views):
    status, numbers = status_and_frames(v, 3)
    ok = " 200 " in status and len(numbers) >= 3 and numbers == sorted(set(numbers))
    print("live view %d: %s, frames %s" % (i + 1, status, numbers[:3]))
    failed += not ok
extra = follow()
status, _ = status_and_frames(extra, 0)
print("live view %d: %s" % (most + 1, status))
failed += " 503 " not in status
extra.close()
served = state_served()
print("state while %d pages follow the live view: %s" % (most, "served" if served else "NOT served"))
failed += not served
for v in views:
    v.close()
again = ""
for _ in range(30):  # a server thread sees its page gone at its next write (a frame later)
    time.sleep(0.1)
    s = follow()
    again, _ = status_and_frames(s, 0)
    s.close()
    if " 200 " in again:
        break
print("a live view after they went: %s" % again)
failed += " 200 " not in again
sys.exit(1 if failed else 0)
