#!/usr/bin/env python3
"""Writes fuzz_lcm_messages' seeds (tests/bench/fuzz/seeds/lcm-*.bin): one well-formed message of
each type as its chunks (a selector byte, a little-endian 16-bit length, the message), encoded
with the Python types lcm-gen makes in the build tree. (The calibrations beside them are
`swimbench render`'s, and the same in JSON by hand.) Usage: make_seeds.py BUILD_DIR"""
import os
import struct
import sys

build = sys.argv[1]
sys.path.insert(0, os.path.join(build, "lcmtypes", "python"))
from swimbench_lcm import (actuator_command_t, actuator_status_t, body_state_t, camera_image_t,  # noqa: E402
                           estop_t, gait_plan_t, node_status_t, plant_reset_t, plant_truth_t,
                           trial_progress_t, trial_result_t)

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "seeds")
os.makedirs(out, exist_ok=True)


def chunk(kind, message):
    data = message.encode()
    return bytes([kind]) + struct.pack("<H", len(data)) + data


plan = gait_plan_t()
plan.utime, plan.plan_id, plan.source, plan.period_s, plan.cycles = 1, 7, "seed 1", 1.0, 3
plan.direction, plan.mode_count, plan.mode_points, plan.gait_points = gait_plan_t.DIRECTION_X, 2, 4, 3
plan.modes = [[1.0, 2.0, 2.0, 1.0], [0.5, -1.0, 1.0, -0.5]]
plan.gait = [[0.5, -0.25, -0.25], [0.0, 0.4, -0.4]]

command = actuator_command_t()
command.utime, command.expires_utime, command.source = 1, 1800000000000000, "seed 1"
command.count, command.setpoint = 3, [0.1, -0.2, 0.3]

body = body_state_t()
body.utime, body.frame, body.t, body.valid, body.reason = 1, 4, 0.066, True, ""
body.centroid, body.heading, body.points = [0.1, -0.05], 0.3, 4
body.backbone_x = [0.0, 0.03, 0.06, 0.09]
body.backbone_y = [0.0, 0.01, 0.0, -0.01]
body.curvature, body.residual_px = [0.0, 12.0, -12.0, 0.0], 0.4

image = camera_image_t()
image.utime, image.frame, image.width, image.height, image.stride = 1, 1, 4, 2, 4
image.pixel_format, image.size, image.data = "GRAY8", 8, bytes(range(8))

# The same as a JPEG frame (a 16x8 gradient, written by Pillow: python3-pil, which Debian's
# matplotlib brings), so that the fuzzer starts inside the JPEG path.
import io  # noqa: E402
from PIL import Image as PilImage  # noqa: E402
jpeg_file = io.BytesIO()
PilImage.frombytes("L", (16, 8), bytes(i * 2 for i in range(128))).save(jpeg_file, "JPEG", quality=80)
jpeg = camera_image_t()
jpeg.utime, jpeg.frame, jpeg.width, jpeg.height, jpeg.stride = 1, 2, 16, 8, 0
jpeg.pixel_format, jpeg.data = "JPEG", jpeg_file.getvalue()
jpeg.size = len(jpeg.data)

reset = plant_reset_t()
reset.utime, reset.to_centre, reset.pose = 1, False, [0.1, 0.2, 0.3]

messages = {
    "lcm-plan": [chunk(0, plan)],
    "lcm-command": [chunk(1, command)],
    "lcm-body": [chunk(2, body)],
    "lcm-images": [chunk(3, image), chunk(3, image)],
    "lcm-jpeg": [chunk(3, jpeg), chunk(3, image)],
    "lcm-reset": [chunk(4, reset)],
    "lcm-others": [chunk(5, actuator_status_t()), chunk(6, plant_truth_t()),
                   chunk(7, node_status_t()), chunk(8, estop_t()), chunk(9, trial_result_t()),
                   chunk(10, trial_progress_t())],
}
for name, chunks in messages.items():
    with open(os.path.join(out, name + ".bin"), "wb") as f:
        f.write(b"".join(chunks))

# fuzz_track_lines' seed: a byte for the period ("@": 64 / 64 s), then 30 frames of a track file
# at 12 frames/s (a body of 6 points gliding forward while a wave runs along it), one invalid.
import json  # noqa: E402
import math  # noqa: E402
lines = []
for f in range(30):
    t = f / 12.0
    if f == 13:
        lines.append(json.dumps({"frame": f, "t": t, "valid": False, "reason": "body not found"}))
        continue
    xs = [0.03 * t + 0.06 * i for i in range(6)]
    kappa = [round(20.0 * math.cos(2 * math.pi * (i / 5.0 - t)), 4) for i in range(6)]
    lines.append(json.dumps({"frame": f, "t": round(t, 6), "valid": True,
                             "centroid": [round(sum(xs) / 6, 6), 0.0], "heading": 0.0,
                             "backbone": [[round(x, 6), 0.0] for x in xs], "curvature": kappa,
                             "quality": {"residual_px": 0.5, "length": 0.3,
                                         "head_from_marker": True}}))
with open(os.path.join(out, "track.jsonl"), "wb") as f:
    f.write(b"@" + "\n".join(lines).encode() + b"\n")
