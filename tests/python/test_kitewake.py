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


def test_a_dict_value_a_file_cannot_hold_is_refused_at_its_key(tmp_path):
    # JSON (the file the dict stands for) holds no bytes, sets or tuple keys,
    # and no dict that contains itself: each refused with its key path
    # (json.dumps would raise a TypeError naming no key, or recurse).
    where = str(tmp_path / "<dict>.yaml")
    loop = {"type": "far"}
    loop["again"] = loop
    for d, key, reason in [
            ({"probe": {"trajectory": b"circle.csv"}}, "probe.trajectory", "a value of type bytes"),
            ({"probe": {"wind": [12, {0}, 0]}}, "probe.wind[1]", "a value of type set"),
            ({"probe": {(1, 2): 3}}, "probe", "a key of type tuple ((1, 2)); a scenario's keys are strings"),
            ({"convection": loop}, "convection.again", "this dict contains itself"),
            # The key's repr is cut at 40 characters, not bytes (a cut inside
            # "€" raised UnicodeDecodeError: the Python dict fuzz target's finding).
            ({"probe": {("€" * 50, 1): 3}}, "probe", "a key of type tuple (('" + "€" * 38 + ")")]:
        with pytest.raises(kitewake.InputError) as e:
            kitewake.from_dict(d, base_dir=tmp_path)
        assert str(e.value).startswith(f"{where}: {key}: {reason}")
        assert e.value.file == where and e.value.key == key and e.value.line is None
    # NumPy arrays and numbers are their values: the same scenario as plain ones.
    plain = {"convection": "far", "wake": {"type": "hybrid", "other_loop_time": 10.0}}
    numpy = {"convection": "far", "wake": {"type": "hybrid", "other_loop_time": np.float64(10.0)}}
    assert kitewake.check(kitewake.from_dict(numpy, base_dir=tmp_path)) == kitewake.check(
        kitewake.from_dict(plain, base_dir=tmp_path))


def test_an_error_quoting_bytes_that_are_not_utf8_is_still_an_input_error(tmp_path):
    # A Latin-1 file's value quoted in the message: the bytes become U+FFFD
    # (Python's text is Unicode), the error stays an InputError at its key.
    bad = tmp_path / "latin1.yaml"
    bad.write_bytes(b'probe:\n  span: "\xe9t\xe9"\n')
    with pytest.raises(kitewake.InputError) as e:
        kitewake.load(str(bad))
    assert e.value.key == "probe.span" and e.value.line == 2
    assert "got '\ufffdt\ufffd'" in str(e.value)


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
    # Python turns SIGINT into KeyboardInterrupt only if SIGINT was not
    # ignored when it started; a shell starts background jobs (`cmd &`, a
    # CI script's children) with SIGINT ignored, where the signal sent here
    # would vanish. Python's own handler is installed for the test, so the
    # interrupt arrives wherever the suite runs.
    import signal

    def progress(step, iteration, objective, infeasibility):
        if step == "power (fictitious forces penalized)" and iteration == 3:
            os.kill(os.getpid(), signal.SIGINT)
        return True

    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        r = kitewake.optimize(_small(tmp_path), out=tmp_path, progress=progress)
    finally:
        signal.signal(signal.SIGINT, previous)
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


def test_simulate_from_python_equals_kitewake_simulate(tmp_path):
    # The CLI's timeseries.csv of the same file (full precision) and the
    # arrays the function returns.
    import csv
    import subprocess
    f = os.path.join(SOURCE, "models", "examples", "single_kite_marching.yaml")
    subprocess.run([os.environ["KITEWAKE_BIN"], "simulate", f, "--out", str(tmp_path / "cli")], check=True,
                   capture_output=True)
    with open(tmp_path / "cli" / "timeseries.csv") as fh:
        rows = list(csv.DictReader(fh))
    r = kitewake.simulate(kitewake.load(f), out=tmp_path / "py")
    assert r["mode"] == "time_marching" and r["table_file"] == "timeseries.csv" and r["error"] is None
    assert set(r["table"]) == set(rows[0]) and len(r["table"]["t"]) == len(rows) > 10
    for key in r["table"]:
        np.testing.assert_array_equal(r["table"][key], [float(x[key]) for x in rows], err_msg=key)
    with open(tmp_path / "cli" / "summary.json") as fh:
        cli = json.load(fh)
    assert r["summary"]["steps"] == cli["steps"] and r["summary"]["status"] == "ok"


def test_an_orbit_mode_returns_its_table(tmp_path):
    f = os.path.join(SOURCE, "models", "examples", "simulate_field_map.yaml")
    r = kitewake.simulate(kitewake.load(f), out=tmp_path)
    assert r["mode"] == "field_map" and r["table_file"] == "field.csv"
    with open(tmp_path / "field.csv") as fh:
        header = fh.readline().strip().split(",")
    assert list(r["table"]) == header
    # Induction factors: finite, and the wake induces something on the plane.
    a = np.stack([r["table"][k] for k in ("a_x", "a_y", "a_z")], axis=1)
    assert np.all(np.isfinite(a)) and np.max(np.abs(a)) > 1e-3


def test_a_result_warm_starts_the_next_solve_as_its_file_does(tmp_path):
    # optimize(warm_start=result) and optimize.warm_start: solution.json are
    # one code path: the same iterations and the same optimum to the bit.
    import yaml
    first = kitewake.optimize(_small(tmp_path), out=tmp_path / "first")
    assert first["status"] == "solved"
    assert {"lambda", "z_lower", "z_upper", "constraint_names"} <= set(first["solution"])
    in_memory = kitewake.optimize(_small(tmp_path), out=tmp_path / "memory", warm_start=first)
    with open(os.path.join(CONFIGS, "optimize_small_ipopt.yaml")) as f:
        d = yaml.safe_load(f)
    d["optimize"]["warm_start"] = str(tmp_path / "first" / "solution.json")
    from_file = kitewake.optimize(kitewake.from_dict(d, base_dir=CONFIGS), out=tmp_path / "file")
    for r in (in_memory, from_file):
        steps = r["summary"]["steps"]
        assert r["status"] == "solved" and [s["step"] for s in steps] == ["warm_start"]
        assert steps[0]["iterations"] <= 3  # from the optimum with its multipliers
    np.testing.assert_array_equal(in_memory["solution"]["values"], from_file["solution"]["values"])
    assert in_memory["summary"]["avg_tether_force_N"] == pytest.approx(first["summary"]["avg_tether_force_N"],
                                                                       rel=1e-7)
    # Only the solution's values (no multipliers) still start there.
    bare = {"names": first["solution"]["names"], "values": first["solution"]["values"]}
    r = kitewake.optimize(_small(tmp_path), out=tmp_path / "bare", warm_start=bare)
    assert r["status"] == "solved" and r["summary"]["steps"][0]["step"] == "warm_start"
    with pytest.raises(kitewake.InputError, match="is not a kitewake solution"):
        kitewake.optimize(_small(tmp_path), out=tmp_path / "bad", warm_start={"names": ["a"], "values": ["x"]})


def test_a_growing_core_takes_its_age_in_seconds_and_grows_by_lamb_oseen():
    # core_growth_viscosity nu_t: an element of age tau (s) is the element of
    # the fixed core sqrt(r0^2 + 4 alpha nu_t tau), alpha = 1.25643 (closed form).
    growing = kitewake.element_wake({"type": "vortex_loop", "core_radius": 2, "core_growth_viscosity": 3})
    element = np.array([[0, 0, 200, 20, 0, 0, 1, 1, 0, 0, 35.0]])
    points = np.array([[0, 17.5 + 3, 200.2], [0, 40, 210]])
    for tau in (0.0, 2.0, 30.0):
        fixed = kitewake.element_wake({"type": "vortex_loop",
                                       "core_radius": float(np.sqrt(4 + 4 * 1.25643 * 3 * tau))})
        np.testing.assert_allclose(growing.element_velocities(points, element, tau, unit="s"),
                                   fixed.element_velocities(points, element, tau, unit="s"), rtol=1e-12)
    with pytest.raises(kitewake.InputError, match="in s, not in periods"):
        growing.element_velocities(points, element, 1.5, unit="T")


def test_the_wake_elements_of_an_optimum_are_its_variables(tmp_path):
    # Single kite with the hybrid wake: the returned elements are the NLP's
    # lifted element variables, and they obey the shedding law's frame
    # (paper B Eq. 22: unit chord along u_a, unit normal orthogonal to it).
    r = kitewake.optimize(kitewake.load(os.path.join(SOURCE, "models", "single_kite_hybrid.yaml")), out=tmp_path)
    assert r["status"] == "solved"
    wake = r["wake"]
    e = wake["elements"]
    n_shed = len(wake["shed_time"])
    assert e.shape == (1, n_shed, 13) and n_shed == 16 and wake["columns"][3] == "strength"
    value = dict(zip(r["solution"]["names"], r["solution"]["values"]))
    for s in (0, 7, 15):
        for c, name in enumerate(wake["columns"]):
            key = [k for k in value if k.startswith(f"element[") and k.endswith(f",{s}] {name}")]
            assert len(key) == 1 and value[key[0]] == e[0, s, c], (s, name)
    period = r["trajectory"]["period"]
    assert np.all(np.diff(wake["shed_time"]) > 0) and 0 < wake["shed_time"][0] < wake["shed_time"][-1] < period
    normal, chord = e[0, :, 4:7], e[0, :, 7:10]
    np.testing.assert_allclose(np.linalg.norm(normal, axis=1), 1, atol=1e-8)
    np.testing.assert_allclose(np.linalg.norm(chord, axis=1), 1, atol=1e-8)
    np.testing.assert_allclose(np.sum(normal * chord, axis=1), 0, atol=1e-8)
    assert np.all(e[0, :, 3] > 0) and wake["width"][0] > 0
    # The strength against the shedding law by hand (paper B Eq. 22, 51):
    # Gamma |u_a| T / M with Gamma = 2 b / (pi AR e) C_L |u_a|, b = sqrt(S AR),
    # the kinematic apparent wind u_inf - dq/dt (10 m/s along x), C_L and dq/dt
    # at the shedding time from the collocation polynomial of its interval
    # (degree d through the interval's start and its d nodes; the shedding rows
    # hold to the solver's tolerance: we get 4e-8).
    tr = r["trajectory"]
    d = 4  # models/single_kite_hybrid.yaml: degree 4 on 8 intervals
    t_nodes = np.concatenate([[0.0], tr["time"]])
    x_nodes = np.vstack([tr["x0"], tr["x"]])
    span, ar, e_span = np.sqrt(20.0 * 10.0), 10.0, 1.0  # single_kite's defaults (S 20 m^2, AR 10, e 1)
    worst = 0.0
    for s_index, ts in enumerate(wake["shed_time"]):
        k = int(ts / (period / 8))
        idx = range(k * d, k * d + d + 1)
        ts_local = (ts - t_nodes[k * d]) / (period / 8)
        tau = (t_nodes[list(idx)] - t_nodes[k * d]) / (period / 8)
        at = [np.polyval(np.polyfit(tau, x_nodes[list(idx), c], d), ts_local) for c in range(8)]
        ua2 = (10.0 - at[3]) ** 2 + at[4] ** 2 + at[5] ** 2
        expected = 2 * span / (np.pi * ar * e_span) * at[6] * ua2 * period / n_shed
        worst = max(worst, abs(e[0, s_index, 3] / expected - 1))
    print("strength against the shedding law:", worst)
    assert worst < 1e-6
    # Shed at the wing: each element lies on the loop through the nodes.
    q = r["trajectory"]["x"][:, 0:3]
    gaps = np.linalg.norm(np.diff(q, axis=0), axis=1).max()
    for p in e[0, :, 0:3]:
        assert np.min(np.linalg.norm(q - p, axis=1)) <= gaps


def test_element_velocity_jacobians_against_central_differences():
    # The derivatives come from the plugin's Dual1 instantiation; central
    # differences of the double calls (and of another core radius) check them.
    settings = {"type": "hybrid", "near_wake_time": 1, "own_loop_time": 1, "other_loop_time": 2, "core_radius": 2}
    wake = kitewake.element_wake(settings)
    assert wake.carried_settings() == [{"name": "core_radius", "unit": "m", "value": 2.0}]
    points = np.array([[12.0, 5.0, 203.0], [40.0, -20.0, 170.0]])
    elements = np.array([[0.0, 0.0, 200.0, 25.0, 0.0, 0.1, 1.0, 1.0, 0.0, 0.0, 35.0],
                         [5.0, 30.0, 190.0, 18.0, 0.2, 0.0, 1.0, 0.9, 0.3, 0.0, 35.0]])
    elements[:, 4:7] /= np.linalg.norm(elements[:, 4:7], axis=1, keepdims=True)
    elements[:, 7:10] /= np.linalg.norm(elements[:, 7:10], axis=1, keepdims=True)
    for own in (False, True):  # a loop, then a dipole
        d = wake.element_velocity_jacobians(points, elements, 1.5, own_wake=own, unit="T")
        J = d["jacobian"]
        assert J.shape == (2, 2, 3, 15) and d["inputs"][-1] == "core_radius"
        u = wake.element_velocities(points, elements, 1.5, own_wake=own, unit="T")
        np.testing.assert_allclose(d["velocity"], u, rtol=1e-14, atol=1e-16)
        scale = np.max(np.abs(J))
        for c in range(14):
            h = 1e-5 * max(1.0, abs((np.hstack([points[0], elements[0]]))[c]))
            dp, dm = points.copy(), points.copy()
            ep, em = elements.copy(), elements.copy()
            if c < 3:
                dp[:, c] += h
                dm[:, c] -= h
            else:
                ep[:, c - 3] += h
                em[:, c - 3] -= h
            fd = (wake.element_velocities(dp, ep, 1.5, own, "T") - wake.element_velocities(dm, em, 1.5, own, "T")) / (2 * h)
            np.testing.assert_allclose(J[..., c], fd, atol=1e-6 * scale, err_msg=d["inputs"][c])
        h = 1e-4
        plus = kitewake.element_wake(dict(settings, core_radius=2 + h)).element_velocities(points, elements, 1.5, own, "T")
        minus = kitewake.element_wake(dict(settings, core_radius=2 - h)).element_velocities(points, elements, 1.5, own, "T")
        np.testing.assert_allclose(J[..., 14], (plus - minus) / (2 * h), atol=1e-6 * scale)
        assert np.any(J[..., 14] != 0)


def test_a_kite_models_jacobian_against_central_differences_and_identities():
    m = kitewake.dynamics({"type": "single_kite"})
    L = m.layout
    assert L["states"]["names"][:6] == ["q.x", "q.y", "q.z", "dq.x", "dq.y", "dq.z"]
    g = m.guess(0.3)
    args = dict(xdot=np.linspace(-1, 1, len(g["x"])), x=g["x"], u=g["u"], z=g["z"], theta=g["theta"],
                w=np.array([[-1.5, 0.4, 0.2]]))
    J = m.jacobian(**args)
    r = m.residual(**args)
    np.testing.assert_array_equal(J["value"], r)
    assert J["x"].shape == (len(L["residuals"]), len(L["states"]["names"])) and J["w"].shape == (len(r), 3)
    for name in ("xdot", "x", "u", "z", "theta", "w"):
        base = np.asarray(args[name], dtype=float).ravel()
        for c in range(base.size):
            h = 1e-6 * max(1.0, abs(base[c]))
            plus, minus = dict(args), dict(args)
            plus[name], minus[name] = base.copy(), base.copy()
            plus[name][c] += h
            minus[name][c] -= h
            fd = (m.residual(**plus) - m.residual(**minus)) / (2 * h)
            scale = np.maximum(1.0, np.max(np.abs(J[name]), axis=1))
            assert np.all(np.abs(J[name][:, c] - fd) <= 1e-6 * scale), (name, c)
    # Kinematics (q' = dq): d F / d q' and d F / d dq are -+ the identity.
    k = J["xdot"][0:3, 0:3]
    np.testing.assert_array_equal(np.abs(k), np.eye(3))
    np.testing.assert_array_equal(J["x"][0:3, 3:6], -k)
    # The airspeed |u_inf + w - dq|: its gradient by w is a unit vector, by dq its opposite.
    o = m.jacobian(**args, of="outputs")
    a = L["outputs"].index("airspeed")
    assert np.linalg.norm(o["w"][a]) == pytest.approx(1, abs=1e-12)
    np.testing.assert_allclose(o["x"][a, 3:6], -o["w"][a], atol=1e-12)
    with pytest.raises(kitewake.InputError, match="x: 2 values, the model's layout has 8"):
        m.residual(x=[1.0, 2.0])
    with pytest.raises(kitewake.InputError, match="did you mean"):
        kitewake.dynamics({"type": "single_kite", "wing_mas": 1})


def test_independent_runs_in_threads_equal_the_same_runs_one_after_the_other(tmp_path):
    # Each run has its own scenario, NLP and output directory; the solver's
    # turns are serialized inside (MUMPS), everything else runs at once.
    import threading
    examples = os.path.join(SOURCE, "models", "examples")
    probe_file = os.path.join(examples, "probe_circle.yaml")
    points = np.array([[10.0, 20.0, 150.0], [-30.0, 0.0, 250.0]])
    serial = kitewake.optimize(_small(tmp_path))
    serial_probe = kitewake.probe(kitewake.load(probe_file), points)
    results, errors = {}, []

    def run(i):
        try:
            results[i] = kitewake.optimize(_small(tmp_path)) if i % 2 == 0 else kitewake.probe(
                kitewake.load(probe_file), points)
        except Exception as e:  # noqa: BLE001 (reported below)
            errors.append(e)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    outs = {results[i]["out"] for i in (0, 2)}
    assert len(outs) == 2 and str(serial["out"]) not in outs  # each its own directory
    for i in (0, 2):
        np.testing.assert_array_equal(results[i]["solution"]["values"], serial["solution"]["values"])
    for i in (1, 3):
        np.testing.assert_array_equal(results[i], serial_probe)


def test_flat_directions_come_back_as_the_file_says(tmp_path):
    # optimize.flat_directions on the NI optimum (Table 4): T sits at its lower
    # bound (1 s), so the bound determines it; every free design parameter held
    # off a maximum lowers the force (a local maximum's reduced Hessian is
    # negative semidefinite), and so does every combination.
    import yaml  # noqa: E402 (Debian's python3-yaml)
    with open(os.path.join(SOURCE, "models", "dual_kite_paper_ni.yaml")) as f:
        d = yaml.safe_load(f)
    d["optimize"]["flat_directions"] = True
    r = kitewake.optimize(kitewake.from_dict(d, base_dir=os.path.join(SOURCE, "models")), out=tmp_path)
    assert r["status"] == "solved"
    flat = r["flat_directions"]
    with open(tmp_path / "flat_directions.json") as f:
        assert json.load(f) == flat
    q = {e["name"]: e for e in flat["quantities"]}
    assert not q["T"]["free"] and q["T"]["value"] == pytest.approx(1.0, abs=1e-6)
    free = [e for e in flat["quantities"] if e["free"]]
    assert free
    assert all(e["relative_change"] <= 0 for e in free)
    assert all(c["relative_change"] <= 0 for c in flat["directions"])
    assert flat["kkt_residual"] < 1e-8
