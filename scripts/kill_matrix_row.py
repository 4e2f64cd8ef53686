#!/usr/bin/env python3
"""Judges one row of the kill matrix (scripts/kill-matrix.sh), or prints the matrix.

    kill_matrix_row.py DIR VICTIM BUDGET IN_FLIGHT KILLED_AT_US PID RC_FIRST STORED RC_RESUME DELAY
    kill_matrix_row.py --table DIR VICTIM...

A row reads the experiment in DIR/exp, the launcher's log, the plant's decoded PLANT_TRUTH
(DIR/truth.jsonl) and the summary the first run left (DIR/summary-first.json), writes DIR/row.json
and prints what it found. The table exits 1 when any row failed.
"""
import json
import os
import re
import sqlite3
import sys

# What the trial in flight may say, by victim.
REASONS = {
    "plant": r"heartbeat|actuator fault|not streaming",
    "actuate": r"heartbeat|ACTUATOR_STATUS|not streaming",
    "track": r"tracking lost|displacement per cycle|no valid frame|tracker is silent",
}
# Seconds from the kill to a safe robot: the controller's 150 ms watchdog (actuate gone), the
# commands' 15 ms expiry and the ramp to the safe value (run gone), both with a frame and some
# scheduling to spare; a lost tracker stops the trial within a second of silence in the tracked
# window, or the trial ends and ramps out: within the trial's length.
SAFE_WITHIN = {"actuate": 0.3, "run": 0.3, "track": 6.0}


def safe(fields):
    return fields["controller_state"] != "OPERATIONAL" or all(
        abs(u) <= 1e-6 for u in fields["setpoint"])


def seconds_to_safe(d, killed_at_us):
    """Seconds from the kill until the robot is safe and stays so for 0.1 s; None if never."""
    path = os.path.join(d, "truth.jsonl")
    if not os.path.exists(path):
        return None
    events = []
    for line in open(path):
        e = json.loads(line)
        if e.get("channel") == "PLANT_TRUTH" and "fields" in e:
            events.append((e["timestamp"], safe({**e["fields"], **e.get("names", {})})))
    after = [(t, s) for t, s in events if t >= killed_at_us]
    for i, (t, s) in enumerate(after):
        if s and all(s2 for t2, s2 in after[i:] if t2 <= t + 100000):
            return (t - killed_at_us) * 1e-6
    return None


def in_flight_verdict(victim, rows, in_flight, stored):
    """What became of the trial the kill hit, and whether that is right."""
    node = victim.split("-")[0]
    if node == "run":
        ok = stored == in_flight
        return ("not recorded" if ok else "recorded %d trials, %d before the kill" % (stored, in_flight)), ok
    row = rows.get(in_flight)
    if row is None:
        return "missing", False
    valid, reason, measured, truth, frames = row
    if valid:
        ok = truth is not None and abs(measured - truth) <= 0.03 * abs(truth) + 1 / 533
        # The frames it measured on: fewer than its neighbours' when the tracker was gone for
        # part of the tracked window.
        seen = ", %d frames" % frames if frames is not None else ""
        if victim == "track-window":  # the row is about a gap inside the window: it must be there
            most = max((r[4] or 0) for k, r in rows.items() if k != in_flight) if len(rows) > 1 else 0
            if frames is None or frames >= most:
                ok, seen = False, seen + " (the kill missed the tracked window: no frame lost)"
            else:
                seen += " of %d" % most
        return "valid, %.4f vs truth %.4f%s" % (measured, truth if truth is not None else float("nan"),
                                                seen), ok
    return "invalid: " + reason, re.search(REASONS[node], reason) is not None


def launch_verdict(d, victim):
    node = victim.split("-")[0]
    if node == "run":
        return "not its child", True
    log = open(os.path.join(d, "launch.log")).read()
    if victim.endswith("-gone"):
        ok = "[launch] %s killed by signal 9; not restarted" % node in log
        return ("left it dead" if ok else "?"), ok
    starts = log.count("[launch] started %s " % node)
    ok = "[launch] %s killed by signal 9; restarting" % node in log and starts >= 2
    return ("restarted" if ok else "not restarted (%d starts)" % starts), ok


def first_run_verdict(d, victim, rc1, rows, in_flight):
    """How the interrupted run ended."""
    node = victim.split("-")[0]
    if node == "run":
        return "killed (%s)" % rc1, rc1 == "137"
    if not victim.endswith("-gone"):
        return "exit %s" % rc1, rc1 == "0"
    path = os.path.join(d, "summary-first.json")
    s = json.load(open(path)) if os.path.exists(path) else {}
    err = open(os.path.join(d, "run.err")).read()
    why = s.get("stop_reason", "")
    stopped = rc1 == "1" and s.get("stopped") and s.get("rig_lost") and "tracker is silent" in why
    refused = [rows[k] for k in sorted(rows) if k > in_flight]
    stopped = stopped and why.split(" (")[0] in err and len(refused) == 2 and all(
        not v and "tracker is silent" in r for v, r, _, _, _ in refused)
    return "exit %s, rig lost" % rc1 if stopped else "exit %s: %s" % (rc1, why or "no stop"), bool(stopped)


def judge(args):
    d, victim, budget, in_flight, killed_at, pid, rc1, stored, rc2, delay = args
    budget, in_flight, killed_at, stored = int(budget), int(in_flight), int(killed_at), int(stored)
    out = {"victim": victim, "delay_s": float(delay), "failures": []}
    fail = out["failures"]
    if pid == "none":
        fail.append("no %s process to kill" % victim)
    store = os.path.join(d, "exp", "trials.sqlite")
    rows = {}
    if os.path.exists(store):
        for t, v, why, m, tr, n in sqlite3.connect("file:%s?mode=ro" % store, uri=True).execute(
                "SELECT trial, valid, reason, displacement, truth_displacement, "
                "json_extract(details, '$.frames') FROM trials"):
            rows[t] = (bool(v), why, m, tr, n)
    out["trial"], ok = in_flight_verdict(victim, rows, in_flight, stored)
    out["trial"] = "%d %s" % (in_flight + 1, out["trial"])
    if not ok:
        fail.append("trial in flight: " + out["trial"])
    out["launch"], ok = launch_verdict(d, victim)
    if not ok:
        fail.append("launch: " + out["launch"])
    out["first_run"], ok = first_run_verdict(d, victim, rc1, rows, in_flight)
    if not ok:
        fail.append("first run: " + out["first_run"])
    node = victim.split("-")[0]
    t_safe = seconds_to_safe(d, killed_at) if node in SAFE_WITHIN else None
    out["safe_s"] = t_safe
    if node in SAFE_WITHIN and (t_safe is None or t_safe > SAFE_WITHIN[node]):
        fail.append("robot safe after %s s (at most %s)" % (t_safe, SAFE_WITHIN[node]))
    summary = os.path.join(d, "exp", "summary.json")
    s = json.load(open(summary)) if os.path.exists(summary) else {}
    once = sorted(rows) == list(range(budget))
    out["resume"] = "not needed" if rc2 == "-" else "exit %s" % rc2
    out["trials"] = "%d of %d%s" % (len(rows), budget, ", each once" if once else "")
    if not once or s.get("trials") != budget or s.get("stopped"):
        fail.append("the experiment did not finish its budget once: %s, summary %s" %
                    (sorted(rows), s.get("trials")))
    if rc2 not in ("-", "0"):
        fail.append("--resume exited " + rc2)
    json.dump(out, open(os.path.join(d, "row.json"), "w"))
    print("%s: %s" % (victim, "PASS" if not fail else "FAIL: " + "; ".join(fail)), flush=True)


def table(d, victims):
    head = ("killed", "kill after (s)", "robot safe", "trial in flight", "launch", "run", "--resume", "trials", "")
    lines, failed = [head], 0
    for v in victims:
        path = os.path.join(d, v, "row.json")
        if not os.path.exists(path):
            lines.append((v, "-", "-", "row did not finish", "-", "-", "-", "-", "FAIL"))
            failed += 1
            continue
        r = json.load(open(path))
        safe_s = "n/a (gone)" if v == "plant" else (
            "never" if r["safe_s"] is None else "%.0f ms" % (1000 * r["safe_s"]))
        lines.append((v, "%.2f" % r["delay_s"], safe_s, r["trial"][:60], r["launch"], r["first_run"],
                      r["resume"], r["trials"], "FAIL" if r["failures"] else "PASS"))
        failed += bool(r["failures"])
    print("| " + " | ".join(lines[0]) + " |")
    print("|" + "---|" * len(head))
    for line in lines[1:]:
        print("| " + " | ".join(line) + " |")
    print("%d of %d rows pass" % (len(victims) - failed, len(victims)))
    return 1 if failed else 0


if __name__ == "__main__":
    if sys.argv[1] == "--table":
        sys.exit(table(sys.argv[2], sys.argv[3:]))
    judge(sys.argv[1:])
