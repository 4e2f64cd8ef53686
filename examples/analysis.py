#!/usr/bin/env python3
"""A sweep a lab would run in a notebook: the serpenoid's efficiency over the amplitude of its
two shape variables and the phase between them, b = a (cos 2 pi t, cos(2 pi t - phase)), at low
Re, drawn as a map with matplotlib and written as CSV beside the figure.

    PYTHONPATH=build/release/python python3 examples/analysis.py --points 21 --out sweep
"""
import argparse
import csv
import math
import os
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # headless: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import swimbench  # noqa: E402

EXAMPLES = pathlib.Path(__file__).resolve().parent


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--points", type=int, default=21, help="grid points per axis (>= 3)")
    p.add_argument("--out", default="analysis", help="output directory")
    a = p.parse_args()
    if a.points < 3:
        p.error("--points must be at least 3")
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)

    gait = swimbench.load_gait(EXAMPLES / "serpenoid_low_re_a6.5.json")
    t = np.arange(gait["gait"].shape[1]) / gait["gait"].shape[1]
    amplitudes = np.linspace(1.0, 8.0, a.points)
    phases = np.linspace(0.0, math.pi, a.points)
    efficiency = np.zeros((phases.size, amplitudes.size))
    rows = []
    for i, phase in enumerate(phases):
        for j, amplitude in enumerate(amplitudes):
            gait["gait"] = amplitude * np.vstack([np.cos(2 * np.pi * t),
                                                  np.cos(2 * np.pi * t - phase)])
            e = swimbench.evaluate(gait, segments=60)
            efficiency[i, j] = e["efficiency"]
            rows.append((amplitude, phase, e["displacement"]["x"], e["cost"], e["efficiency"]))

    with open(out / "serpenoid_sweep.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["amplitude", "phase_rad", "displacement_x", "cost", "efficiency"])
        w.writerows(rows)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    im = ax.pcolormesh(amplitudes, np.degrees(phases), efficiency, shading="auto")
    fig.colorbar(im, ax=ax, label="efficiency |x| / S")
    ax.set_xlabel("amplitude a (1/L)")
    ax.set_ylabel("phase between the shape variables (degrees)")
    ax.set_title("serpenoid, low Re")
    fig.tight_layout()
    fig.savefig(out / "serpenoid_sweep.png", dpi=120)

    i, j = np.unravel_index(np.argmax(efficiency), efficiency.shape)
    print(f"best of {efficiency.size}: efficiency {efficiency[i, j]:.4f} at amplitude "
          f"{amplitudes[j]:.2f}, phase {math.degrees(phases[i]):.0f} degrees")
    # In phase (a line in shape space) the body only wags: no net motion, whatever the amplitude.
    if np.max(efficiency[0]) > 1e-6 * np.max(efficiency):
        print("unexpected: motion with the shape variables in phase", file=sys.stderr)
        return 1
    print(f"wrote {os.path.join(out, 'serpenoid_sweep.png')} and serpenoid_sweep.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
