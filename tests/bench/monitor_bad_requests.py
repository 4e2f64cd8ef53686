#!/usr/bin/env python3
"""Sends the monitor malformed, oversized and unserved requests, each on its own connection;
every one must be answered with a 4xx status (or, for bytes that are no request at all, the
connection closed without a 2xx), and the server must still serve /state.json afterwards, with
each refusal counted. Usage: monitor_bad_requests.py HOST PORT"""
import json
import socket
import sys

host, port = sys.argv[1], int(sys.argv[2])
CASES = [
    ("path outside the page", b"GET /../../etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("a file of the machine", b"GET /etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("encoded dot-dot", b"GET /%2e%2e/%2e%2e/etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("a page it has not", b"GET /index.html HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("HEAD of nothing", b"HEAD /nothing HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("e-stop by GET", b"GET /estop HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("a frame after no number", b"GET /frame.jpg?after=abc HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("PUT", b"PUT / HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\n\r\n"),
    ("DELETE", b"DELETE /state.json HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("POST to the state", b"POST /state.json HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\n\r\n"),
    ("oversized body", b"POST /estop HTTP/1.1\r\nHost: x\r\nContent-Length: 100000\r\n\r\n" + b"a" * 100000),
    ("oversized request line", b"GET /" + b"a" * 20000 + b" HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("no method", b"/ HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("no version", b"GET /\r\nHost: x\r\n\r\n"),
    ("garbage line", b"GARBAGE\r\n\r\n"),
    ("lower-case method", b"get / HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("bad length", b"POST /estop HTTP/1.1\r\nHost: x\r\nContent-Length: abc\r\n\r\n"),
    ("negative length", b"POST /estop HTTP/1.1\r\nHost: x\r\nContent-Length: -5\r\n\r\n"),
    ("bad chunk", b"POST /estop HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\n\r\n"),
    ("NUL in the path", b"GET /\x00etc HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("absolute URL elsewhere", b"GET http://example.invalid/etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("binary", bytes(range(256)) + b"\r\n\r\n"),
    ("unknown method", b"BREW /pot HTTP/1.1\r\nHost: x\r\n\r\n"),
    ("huge header", b"GET /state.json HTTP/1.1\r\nHost: x\r\nX-A: " + b"b" * 20000 + b"\r\n\r\n"),
]


# Served on purpose, and why: cpp-httplib skips a header line without a colon and answers the
# rest of the request; for a GET of the state that is harmless, so it is reported, not refused.
TOLERATED = [
    ("header without colon", b"GET /state.json HTTP/1.1\r\nHost x\r\nBroken\r\n\r\n", "200"),
]


def ask(data):
    with socket.create_connection((host, port), timeout=5) as s:
        try:
            s.sendall(data)
        except OSError:
            pass  # refused while we were still sending: the answer may still be there
        reply = b""
        try:  # the status line is all we judge; the server may keep the connection open
            while b"\r\n" not in reply and len(reply) < 65536:
                chunk = s.recv(4096)
                if not chunk:
                    break
                reply += chunk
        except OSError:
            pass
    return reply.split(b"\r\n", 1)[0].decode("latin-1")


def refused_so_far():
    reply = b""
    with socket.create_connection((host, port), timeout=5) as s:
        s.sendall(b"GET /state.json HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
        while True:
            chunk = s.recv(65536)
            if not chunk:
                break
            reply += chunk
    head, _, body = reply.partition(b"\r\n\r\n")
    assert head.startswith(b"HTTP/1.1 200"), head[:80]
    return json.loads(body)["requests"]["refused"]


before = refused_so_far()
failed = 0
answered = 0
for name, data in CASES:
    status = ask(data)
    code = status.split(" ")[1] if status.startswith("HTTP/1.1 ") else ""
    if code.startswith("4"):
        answered += 1
        print(f"ok  {name}: {status}")
    elif status == "":
        print(f"ok  {name}: connection closed without an answer")
    else:
        failed += 1
        print(f"BAD {name}: {status!r}")
for name, data, expected in TOLERATED:
    status = ask(data)
    ok = status.startswith("HTTP/1.1 " + expected)
    failed += 0 if ok else 1
    print(f"{'ok ' if ok else 'BAD'} {name} (tolerated: the broken line is skipped): {status}")
after = refused_so_far()
print(f"{len(CASES)} bad requests, {answered} refused with 4xx; the server counted {after - before} refusals"
      " and still answers")
if failed or answered < 20 or after - before < answered:
    sys.exit(1)
