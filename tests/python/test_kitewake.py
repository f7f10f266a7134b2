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
