#!/usr/bin/env python3
"""Speed of batch evaluation (issue: 300 gaits per second per core, two modes at N = 100, the
evaluation's own cost plus parsing) and of the Python call against it (within 10 %).

Makes GAITS two-mode gaits at N = 100 from examples/two_mode_low_re.json (amplitudes scaled by
0.6 to 1.2, rows shifted in time by a random number of control points), at low and at high Re;
then, pinned to one core, times `swimbench evaluate --batch` over all of them (the whole
process: start, parsing, evaluation, output) and `swimbench.evaluate(dict)` from Python over the
same gaits, REPEATS times each, and prints the medians as a table.

    scripts/bench-batch.py [BUILD_DIR=build/release] [--gaits 300] [--repeats 5] [--core 1]
"""
import argparse
import json
import os
import pathlib
import random
import statistics
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent


def gaits(count, re, seed):
    base = json.loads((ROOT / "examples" / "two_mode_low_re.json").read_text())
    base.pop("result", None)
    base["swimmer"] = {"re": "low", "drag_ratio": 2.0} if re == "low" else {"re": "high",
                                                                          "slenderness": 100.0}
    rng = random.Random(seed)
    out = []
    for i in range(count):
        g = json.loads(json.dumps(base))
        scale = rng.uniform(0.6, 1.2)
        for r, row in enumerate(g["gait"]):
            k = rng.randrange(len(row)) if r else 0
            g["gait"][r] = [scale * v for v in row[k:] + row[:k]]
        g["id"] = i
        out.append(g)
    return out


def time_batch(binary, lines, core):
    start = time.perf_counter()
    r = subprocess.run(["taskset", "-c", str(core), binary, "evaluate", "--batch"], input=lines,
                       capture_output=True, text=True, check=False)
    seconds = time.perf_counter() - start
    answers = [json.loads(l) for l in r.stdout.splitlines()]
    if r.returncode != 0 or len(answers) != lines.count("\n"):
        sys.exit(f"evaluate --batch failed ({r.returncode}): {r.stderr}")
    return seconds


def time_python(module_dir, gait_list, core):
    # A fresh interpreter pinned to the core, so the two are measured alike.
    code = (
        "import json, sys, time, swimbench\n"
        "gs = json.load(sys.stdin)\n"
        "start = time.perf_counter()\n"
        "for g in gs: swimbench.evaluate(g)\n"
        "print(time.perf_counter() - start)\n")
    env = dict(os.environ, PYTHONPATH=str(module_dir))
    r = subprocess.run(["taskset", "-c", str(core), "/usr/bin/python3", "-c", code],
                       input=json.dumps(gait_list), capture_output=True, text=True, env=env,
                       check=False)
    if r.returncode != 0:
        sys.exit(f"python evaluation failed: {r.stderr}")
    return float(r.stdout)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("build", nargs="?", default="build/release")
    p.add_argument("--gaits", type=int, default=300)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--core", type=int, default=1)
    a = p.parse_args()
    build = pathlib.Path(a.build)
    binary = str(build / "swimbench")
    print(f"{a.gaits} two-mode gaits at N = 100, {a.repeats} repeats, medians, pinned to core "
          f"{a.core} of {os.cpu_count()}")
    print("| Re | evaluate --batch: gaits/s | per gait | Python evaluate(): gaits/s | per call "
          "| Python / batch |")
    print("|---|---|---|---|---|---|")
    for re in ("low", "high"):
        gs = gaits(a.gaits, re, seed=1 if re == "low" else 2)
        lines = "".join(json.dumps(g) + "\n" for g in gs)
        batch = statistics.median(time_batch(binary, lines, a.core) for _ in range(a.repeats))
        py = statistics.median(time_python(build / "python", gs, a.core)
                               for _ in range(a.repeats))
        n = len(gs)
        print(f"| {re} | {n / batch:.0f} | {1000 * batch / n:.2f} ms | {n / py:.0f} | "
              f"{1000 * py / n:.2f} ms | {py / batch:.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
