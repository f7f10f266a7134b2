"""`import kitewake` against the CLI and the framework's own checks.

Run by ctest (python.module): PYTHONPATH has the built module,
KITEWAKE_SOURCE the source tree and KITEWAKE_CLI_NI the CLI's summary.json
of models/dual_kite_paper_ni.yaml (the fixture of cli.optimize_ni_reproduces_table4).
"""
import json
import os

import numpy as np
import pytest

import kitewake

SOURCE = os.environ["KITEWAKE_SOURCE"]
CONFIGS = os.path.join(SOURCE, "tests", "integration", "configs")


def test_table4_ni_through_python_equals_the_cli(tmp_path):
    # The same run as `kitewake optimize models/dual_kite_paper_ni.yaml`:
    # the same optimum to round-off (paper B Table 4, NI column: 8822.8 kN).
    with open(os.environ["KITEWAKE_CLI_NI"]) as f:
        cli = json.load(f)
    r = kitewake.optimize(kitewake.load(os.path.join(SOURCE, "models", "dual_kite_paper_ni.yaml")), out=tmp_path)
    assert r["status"] == "solved" and r["error"] is None
    s = r["summary"]
    for key in ("avg_tether_force_N", "avg_airspeed_mps", "half_period_s", "l_s_m", "d_t_m", "d_s_m"):
        assert s[key] == pytest.approx(cli[key], rel=1e-9), key
    assert abs(s["avg_tether_force_N"] / 8822.8e3 - 1) < 1.5e-3
    # The arrays are the run's: one row per collocation node, the layout's columns.
    t = r["trajectory"]
    assert t["x"].shape == (len(t["time"]), len(r["names"]["states"]))
    assert t["u"].shape[1] == len(r["names"]["controls"])
    assert len(r["solution"]["names"]) == len(r["solution"]["values"])
    # ... and the files of the CLI beside them.
    with open(tmp_path / "summary.json") as f:
        assert json.load(f)["avg_tether_force_N"] == s["avg_tether_force_N"]


def test_an_input_error_is_a_value_error_with_its_location():
    bad = os.path.join(CONFIGS, "optimize_sensitivity_unknown.yaml")
    with pytest.raises(kitewake.InputError) as e:
        kitewake.check(kitewake.load(bad))
    assert isinstance(e.value, ValueError)
    assert e.value.file == bad and e.value.line == 6 and e.value.column == 18
    assert e.value.key == "optimize.sensitivities"
    assert "'dynamics.wind_sped' is not a setting the components carry" in str(e.value)


def test_a_dict_is_validated_as_a_file(tmp_path):
    with pytest.raises(kitewake.InputError) as e:
        kitewake.from_dict({"dynamics": {"type": "single_kite", "wind_sped": 3}}, base_dir=tmp_path)
    assert e.value.file == str(tmp_path / "<dict>.yaml") and e.value.line is not None
    assert "did you mean 'wind_speed'" in str(e.value)
    # A valid dict checks like the file it stands for.
    with open(os.path.join(CONFIGS, "optimize_small_ipopt.yaml")) as f:
        text = f.read()
    import yaml  # noqa: E402 (Debian's python3-yaml)
    d = kitewake.from_dict(yaml.safe_load(text), base_dir=CONFIGS)
    assert kitewake.check(d) == kitewake.check(kitewake.load(os.path.join(CONFIGS, "optimize_small_ipopt.yaml")))


def test_plugins_and_their_pages():
    names = {p["name"]: p for p in kitewake.plugins()}
    assert {"hybrid", "dual_kite", "ipopt", "far", "gaunaa"} <= set(names)
    assert names["hybrid"]["interface"] == "element wake"
    assert "core_radius" in kitewake.describe("hybrid")
    with pytest.raises(kitewake.InputError):
        kitewake.describe("no_such_plugin")


def test_a_failed_solve_returns_its_last_iterate(tmp_path):
    # max_iter 3: the CLI exits 1 with status iteration_limit; Python returns
    # that status, the reason and the last iterate instead of raising.
    with open(os.path.join(CONFIGS, "optimize_small_ipopt.yaml")) as f:
        import yaml
        d = yaml.safe_load(f)
    d["solver"] = {"type": "ipopt", "max_iter": 3, "print_level": 0}
    r = kitewake.optimize(kitewake.from_dict(d, base_dir=CONFIGS), out=tmp_path)
    assert r["status"] == "iteration_limit"
    assert "did not converge" in r["error"]
    assert np.all(np.isfinite(r["solution"]["values"]))


def test_a_probe_from_numpy_equals_kitewake_probe(tmp_path):
    # The CLI's `kitewake probe` on the same file and points, run here.
    import csv
    import subprocess
    examples = os.path.join(SOURCE, "models", "examples")
    points_csv = os.path.join(examples, "probe_points.csv")
    out = tmp_path / "u.csv"
    subprocess.run([os.environ["KITEWAKE_BIN"], "probe", os.path.join(examples, "probe_circle.yaml"),
                    "--points", points_csv, "--out", str(out)], check=True, capture_output=True)
    with open(out) as f:
        cli = np.array([[float(r[k]) for k in ("ux", "uy", "uz")] for r in csv.DictReader(f)])
    with open(points_csv) as f:
        points = np.array([[float(r[k]) for k in ("x", "y", "z")]
                           for r in csv.DictReader(line for line in f if not line.startswith("#"))])
    u = kitewake.probe(kitewake.load(os.path.join(examples, "probe_circle.yaml")), points)
    assert u.shape == points.shape
    np.testing.assert_allclose(u, cli, rtol=1e-9, atol=1e-12)  # the CSV's digits


def test_element_velocities_over_arrays_equal_the_calls_one_by_one():
    wake = kitewake.element_wake({"type": "hybrid", "near_wake_time": 1, "own_loop_time": 1,
                                  "other_loop_time": 2, "core_radius": 2})
    assert wake.form(0.5, own_wake=True, unit="T") == "ignored"
    assert wake.form(1.5, own_wake=True, unit="T") == "dipole"
    assert wake.form(1.5, own_wake=False, unit="T") == "loop"
    rng = np.random.default_rng(3)
    points = rng.uniform(-60, 60, (5, 3)) + [0, 0, 200]
    elements = np.zeros((4, 11))
    elements[:, 0:3] = rng.uniform(-30, 30, (4, 3)) + [0, 0, 200]
    elements[:, 3] = rng.uniform(10, 30, 4)
    elements[:, 4:7] = [0, 0, 1]      # normal
    elements[:, 7:10] = [1, 0, 0]     # chord
    elements[:, 10] = 35.0            # width
    for own in (False, True):
        u = wake.element_velocities(points, elements, 1.5, own_wake=own, unit="T")
        assert u.shape == (5, 4, 3)
        for i in range(5):
            for j in range(4):
                one = wake.element_velocities(points[i:i + 1], elements[j:j + 1], 1.5, own_wake=own, unit="T")
                assert np.array_equal(one[0, 0], u[i, j])
        assert np.all(np.isfinite(u)) and np.any(u != 0)
    # The loop and the dipole differ near the element and agree far away
    # (the dipole is the loop's far field, paper B Sect. 3.2).
    far = np.array([[0.0, 0.0, 5000.0]])
    e0 = elements[:1]
    loop = wake.element_velocities(far, e0, 1.5, own_wake=False, unit="T")[0, 0]
    dipole = wake.element_velocities(far, e0, 1.5, own_wake=True, unit="T")[0, 0]
    np.testing.assert_allclose(loop, dipole, rtol=1e-3)
    with pytest.raises(kitewake.InputError):
        wake.element_velocities(points, elements[:, :5], 1.0)


def _small(tmp_path):
    import yaml
    with open(os.path.join(CONFIGS, "optimize_small_ipopt.yaml")) as f:
        d = yaml.safe_load(f)
    return kitewake.from_dict(d, base_dir=CONFIGS)


def test_progress_reaches_every_step_and_can_stop_the_solve(tmp_path):
    seen = []

    def progress(step, iteration, objective, infeasibility):
        seen.append((step, iteration))
        return not (step == "power" and iteration == 5)  # stop the last step at its 5th iteration

    r = kitewake.optimize(_small(tmp_path), out=tmp_path, progress=progress)
    steps = [s for s, _ in seen]
    assert steps[0] == "tracking" and "power" in steps
    assert seen[-1] == ("power", 5)
    assert r["status"] == "stopped" and not r["interrupted"]
    assert r["summary"]["steps"][-1]["iterations"] == 5
    assert np.all(np.isfinite(r["solution"]["values"]))


def test_an_interrupted_solve_returns_its_last_iterate(tmp_path):
    # Ctrl-C: the interrupt arrives while the solver runs (here sent from the
    # progress callback itself); the solve stops cleanly and the last
    # iterate, with its files, comes back.
    import signal

    def progress(step, iteration, objective, infeasibility):
        if step == "power (fictitious forces penalized)" and iteration == 3:
            os.kill(os.getpid(), signal.SIGINT)
        return True

    r = kitewake.optimize(_small(tmp_path), out=tmp_path, progress=progress)
    assert r["interrupted"] and r["status"] == "stopped"
    assert r["summary"]["steps"][-1]["step"] == "power (fictitious forces penalized)"
    assert np.all(np.isfinite(r["trajectory"]["x"]))
    assert (tmp_path / "solution.json").exists()


def test_an_exception_in_the_callback_reaches_the_caller(tmp_path):
    def progress(step, iteration, objective, infeasibility):
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        kitewake.optimize(_small(tmp_path), out=tmp_path, progress=progress)


def test_steady_from_python_equals_kitewake_steady(tmp_path):
    # Paper T Fig. B1's case: the CLI's steady.csv and the arrays agree.
    import csv
    import subprocess
    f = os.path.join(SOURCE, "models", "trevisi", "b1.yaml")
    subprocess.run([os.environ["KITEWAKE_BIN"], "steady", f, "--out", str(tmp_path / "cli")], check=True,
                   capture_output=True)
    with open(tmp_path / "cli" / "steady.csv") as fh:
        rows = list(csv.DictReader(fh))
    r = kitewake.steady(kitewake.load(f), out=tmp_path / "py")
    assert len(r["CL"]) == len(rows) > 5
    for key in ("CL", "G_implicit", "G_gaunaa", "a_z"):
        np.testing.assert_allclose(r[key], [float(x[key]) for x in rows], rtol=1e-9)
