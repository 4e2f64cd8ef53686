"""The Python module against independent references: conventions.md's published anchor, a
hand-derived curvature, central differences of the evaluation, the time-reversal symmetry of
low-Re swimming, the command line's own output for the same options, and a store read with
Python's sqlite3 from the documented columns."""
import json
import math
import os
import pathlib
import select
import sqlite3
import subprocess

import numpy as np
import pytest

import swimbench

EXAMPLES = pathlib.Path(os.environ["SWIMBENCH_EXAMPLES"])
BINARY = os.environ["SWIMBENCH_BINARY"]
SERPENOID = EXAMPLES / "serpenoid_low_re_a6.5.json"
REFUSED = pathlib.Path(os.environ["SWIMBENCH_TEST_DATA"]) / "refused"


def cli(*args):
    return subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, check=False)


def test_evaluate_meets_the_published_serpenoid_anchor():
    e = swimbench.evaluate(SERPENOID)
    # conventions.md: |x| = 0.1747, S = 0.690, efficiency 0.253 (N >= 1000), within 0.5 % at 100.
    assert e["efficiency"] == pytest.approx(0.253, rel=0.005)
    assert abs(e["displacement"]["x"]) == pytest.approx(0.1747, rel=0.005)
    assert e["cost"] == pytest.approx(0.690, rel=0.005)
    assert e["efficiency"] == pytest.approx(abs(e["displacement"]["x"]) / e["cost"], rel=1e-12)


def test_evaluate_gives_what_the_command_line_prints():
    for name, options in [("three_link_low_re.json", dict(direction="y", segments=37)),
                          ("serpenoid_high_re_a6.5.json", {})]:
        r = cli("evaluate", EXAMPLES / name, "--json", "--direction", options.get("direction", "x"),
                "--segments", options.get("segments", 100))
        assert r.returncode == 0, r.stderr
        assert swimbench.evaluate(EXAMPLES / name, **options) == json.loads(r.stdout)


def test_a_gait_as_a_dict_with_numpy_rows_evaluates_as_its_file():
    g = swimbench.load_gait(SERPENOID)
    assert isinstance(g["gait"], np.ndarray) and g["gait"].shape == (2, 10)
    assert swimbench.evaluate(g) == swimbench.evaluate(str(SERPENOID))
    # A gait made in Python: the serpenoid at amplitude 4 (conventions.md: efficiency 0.216).
    t = np.arange(10) / 10
    g["gait"] = 4.0 * np.vstack([np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)])
    assert swimbench.evaluate(g)["efficiency"] == pytest.approx(0.216, rel=0.005)


def test_write_gait_round_trips(tmp_path):
    g = swimbench.load_gait(EXAMPLES / "two_mode_low_re.json")
    out = tmp_path / "copy.json"
    swimbench.write_gait(out, g)
    again = swimbench.load_gait(out)
    assert np.array_equal(again["gait"], g["gait"])
    assert again["modes"] == g["modes"]
    assert cli("evaluate", out, "--json").returncode == 0


def test_time_reversal_swims_the_other_way_at_low_re():
    # Stokes flow is kinematically reversible: the gait run backwards undoes the motion.
    g = swimbench.load_gait(SERPENOID)
    forward = swimbench.evaluate(g)
    g["gait"] = np.roll(g["gait"][:, ::-1], 1, axis=1)
    backward = swimbench.evaluate(g)
    assert backward["displacement"]["x"] == pytest.approx(-forward["displacement"]["x"], rel=1e-4)
    assert backward["cost"] == pytest.approx(forward["cost"], rel=1e-9)


def test_curvature_field_is_the_modes_times_the_shape_variables():
    # The serpenoid's modes are cos and sin of 2 pi s; at t = 0 its shape variables are the first
    # control points (6.5, 0): kappa(s, 0) = 6.5 cos(2 pi s).
    field = swimbench.curvature_field(SERPENOID, ns=41, nt=20)
    assert field.shape == (20, 41)
    s = np.linspace(0.0, 1.0, 41)
    assert np.max(np.abs(field[0] - 6.5 * np.cos(2 * np.pi * s))) < 1e-9


def test_gradient_agrees_with_central_differences_of_the_evaluation():
    g = swimbench.load_gait(EXAMPLES / "two_mode_low_re.json")
    grad = swimbench.gradient(g, tolerance=1e-12)
    x = grad["x"]
    assert grad["d_efficiency"].shape == x.shape and grad["d_displacement"].shape == (3, x.size)
    assert grad["efficiency"] == pytest.approx(swimbench.evaluate(g, tolerance=1e-12)["efficiency"],
                                               rel=1e-7)
    design = grad["layout"]["design"]
    rows = grad["layout"]["gait"]
    assert sum(d["length"] for d in design) + sum(r["length"] for r in rows) == x.size

    def efficiency_at(k, h):
        moved = {**g, "gait": g["gait"].copy(), "modes": json.loads(json.dumps(g["modes"]))}
        for d in design:
            if d["offset"] <= k < d["offset"] + d["length"]:
                moved["modes"][d["mode"]]["control_points"][k - d["offset"]] += h
        for r in rows:
            if r["offset"] <= k < r["offset"] + r["length"]:
                moved["gait"][r["mode"], k - r["offset"]] += h
        return swimbench.evaluate(moved, tolerance=1e-12)["efficiency"]

    picks = [design[0]["offset"] + 3, rows[0]["offset"] + 2, rows[1]["offset"] + 7]
    for k in picks:
        h = 1e-5
        fd = (efficiency_at(k, h) - efficiency_at(k, -h)) / (2 * h)
        assert grad["d_efficiency"][k] == pytest.approx(fd, rel=1e-4, abs=1e-7), k


def test_optimize_takes_the_command_lines_options_and_gives_its_result(tmp_path):
    out = tmp_path / "opt.json"
    r = cli("optimize", "--swimmer", "serpenoid", "--max-evaluations", 25, "--out", out)
    assert r.returncode == 0, r.stderr
    want = json.loads(out.read_text())
    got = swimbench.optimize("serpenoid", max_evaluations=25)
    for key in ("efficiency", "cost", "iterations", "termination", "algorithm"):
        assert got["result"][key] == want["result"][key], key
    assert np.allclose(got["gait"]["gait"], want["gait"], rtol=0, atol=1e-12)
    # The optimum beats its start (the circle of amplitude 6.5) and evaluates as it says.
    assert got["result"]["efficiency"] > swimbench.evaluate(SERPENOID)["efficiency"]
    assert swimbench.evaluate(got["gait"], tolerance=1e-9)["efficiency"] == pytest.approx(
        got["result"]["efficiency"], rel=1e-6)


def run_short_experiment(tmp_path):
    config = tmp_path / "experiment.yaml"
    config.write_text(f"""plant: {EXAMPLES / 'mismatch-plant.yaml'}
actuate: {EXAMPLES / 'mismatch-actuate.yaml'}
gait: {EXAMPLES / 'two_mode_low_re.json'}
period_s: 1.0
trials: 3
measure_cycles: 1
identify: false
grade: false
""")
    r = cli("run", config, "--out", tmp_path / "exp")
    assert r.returncode == 0, r.stdout + r.stderr
    return tmp_path / "exp"


def test_read_experiment_gives_the_stores_trials(tmp_path):
    exp = run_short_experiment(tmp_path)
    got = swimbench.read_experiment(exp)
    assert got["summary"] is not None and got["summary"]["objective"] in ("geometric", "energy")
    db = sqlite3.connect(exp / "trials.sqlite")
    rows = db.execute("SELECT trial, kind, valid, efficiency, parameters, details FROM trials "
                      "ORDER BY trial").fetchall()
    assert len(got["trials"]) == len(rows) == 3
    for t, (index, kind, valid, efficiency, parameters, details) in zip(got["trials"], rows):
        assert (t["trial"], t["kind"], t["valid"]) == (index, kind, bool(valid))
        assert t["efficiency"] == pytest.approx(efficiency, rel=1e-15, abs=1e-300)
        assert np.array_equal(t["parameters"], np.array(json.loads(parameters), dtype=float))
        assert t["details"] == json.loads(details)
        objective = json.loads(details)["objectives"]["geometric"]["efficiency"]
        assert (math.isnan(t["geometric_efficiency"]) if objective is None
                else t["geometric_efficiency"] == objective)
    pandas = pytest.importorskip("pandas")
    frame = swimbench.trials_frame(exp)
    assert isinstance(frame, pandas.DataFrame) and list(frame.index) == [0, 1, 2]
    assert list(frame["kind"]) == [t["kind"] for t in got["trials"]]


def holding_itself():
    loop = []
    loop.append(loop)
    return loop


@pytest.mark.parametrize("mutate, error, words", [
    (lambda g: g.update(gait=g["gait"][:1]), ValueError, ["'gait'", "one row per mode"]),
    (lambda g: g["gait"].__setitem__((0, 3), np.nan), ValueError, ["'gait[0][3]'", "finite"]),
    (lambda g: g.update(gait=np.zeros((2, 10, 2))), ValueError, ["'gait[0][0]'", "number"]),
    (lambda g: g["swimmer"].update(re="medium"), ValueError, ["'swimmer.re'"]),
    (lambda g: g.update(modes={1, 2}), ValueError, ["modes", "set"]),
    (lambda g: g.update(notes=holding_itself()), ValueError, ["nested deeper"]),
])
def test_bad_gaits_raise_value_errors_naming_the_field(mutate, error, words):
    g = swimbench.load_gait(SERPENOID)
    mutate(g)
    with pytest.raises(error) as raised:
        swimbench.evaluate(g)
    for w in words:
        assert w in str(raised.value), str(raised.value)


def test_bad_arguments_raise_value_errors_naming_them(tmp_path):
    cases = [
        (lambda: swimbench.optimize("eel"), ["swimmer", "eel"]),
        (lambda: swimbench.optimize("serpenoid", re="medium"), ["re"]),
        (lambda: swimbench.evaluate(SERPENOID, segments=1), ["segments"]),
        (lambda: swimbench.evaluate(SERPENOID, direction="z"), ["direction", "z"]),
        (lambda: swimbench.curvature_field(SERPENOID, ns=1), ["ns"]),
        (lambda: swimbench.evaluate(REFUSED / "amplitude_1e6.json"), ["refused: ", "two full turns"]),
        (lambda: swimbench.read_experiment(tmp_path), ["trials.sqlite"]),
    ]
    for call, words in cases:
        with pytest.raises(ValueError) as raised:
            call()
        for w in words:
            assert w in str(raised.value), str(raised.value)
    still = swimbench.load_gait(EXAMPLES / "two_mode_low_re.json")
    still["gait"] = np.zeros_like(still["gait"])
    assert swimbench.evaluate(still)["efficiency"] == 0.0
    with pytest.raises(ValueError, match="cost 0"):
        swimbench.gradient(still)
    with pytest.raises(FileNotFoundError):
        swimbench.evaluate(tmp_path / "missing.json")
    with pytest.raises(FileNotFoundError):
        swimbench.read_experiment(tmp_path / "missing")


def test_batch_answers_each_line_before_the_next_is_written():
    # A program driving `evaluate --batch` through a pipe writes a gait, waits for its answer, then
    # writes the next: each answer must arrive while stdin is still open (flushed per line).
    gait = json.loads((EXAMPLES / "two_mode_low_re.json").read_text())
    proc = subprocess.Popen([BINARY, "evaluate", "--batch"], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        for i, line in enumerate([dict(gait, id="first"), "not json", dict(gait, id="third")]):
            proc.stdin.write((line if isinstance(line, str) else json.dumps(line)) + "\n")
            proc.stdin.flush()
            ready, _, _ = select.select([proc.stdout], [], [], 30.0)
            assert ready, "no answer to line %d while stdin stayed open" % (i + 1)
            answer = json.loads(proc.stdout.readline())
            assert answer["line"] == i + 1
            if isinstance(line, str):
                assert "not valid JSON" in answer["error"]["message"]
            else:
                assert answer["id"] == line["id"]
                assert answer["evaluation"]["efficiency"] > 0
        proc.stdin.close()
        assert proc.wait(timeout=30) == 2  # one line was refused
        assert "1 of 3 lines refused" in proc.stderr.read()
    finally:
        if proc.poll() is None:
            proc.kill()
