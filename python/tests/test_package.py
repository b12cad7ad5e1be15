"""The Python package against the command line: the same inputs give the same values."""

import csv
import io
import json
import os
import subprocess

import numpy as np
import pytest

import impctl

CLI = os.environ["IMPCTL_CLI"]
SOURCE = os.environ["IMPCTL_SOURCE_DIR"]


def cli(*args):
    out = subprocess.run([CLI, *args], cwd=SOURCE, capture_output=True, text=True, check=True)
    return out.stdout


def config(name):
    return os.path.join(SOURCE, "configs", name)


def test_analyze_equals_the_cli_json():
    assert impctl.analyze()["methods"] == json.loads(cli("analyze", "--json"))["methods"]
    mine = impctl.analyze(config("paper-1d.yaml"), set={"impedance.damping": 400, "errors.eps_M": 0.5})
    theirs = json.loads(cli("analyze", "--json", "--config", config("paper-1d.yaml"), "--set",
                            "impedance.damping=400", "--set", "errors.eps_M=0.5"))
    assert mine["methods"] == theirs["methods"]
    assert mine["config"] == theirs["config"]


def test_analyze_values_of_the_paper():
    r = impctl.analyze()
    db, pb, im = r["methods"]
    assert db["controller"]["eigenvalues"][0] == pytest.approx([-35.0 / 6.0, 9.0905934288631], abs=1e-9)
    assert pb["robustness"]["eps_B"]["upper"] == pytest.approx(46.0 / (1400.0 / 7.5 / 2.0), abs=1e-12)
    assert im["robustness"]["eps_B"]["upper_end"] == "stability_lost"


def test_sampled_analysis_and_tune_equal_the_cli_json():
    mine = impctl.analyze_sampled(period=0.002, delay=1)
    theirs = json.loads(cli("analyze", "--json", "--sampled", "--period", "0.002", "--delay", "1"))["sampled"]
    assert mine == theirs
    box = {"eps_M": (-0.3, 0.3), "eps_B": (-0.1, 0.2)}
    mine = impctl.tune(box, sampled=True, period=0.01, pareto=[0.5, 1.0], grid=17)
    theirs = json.loads(cli("tune", "--json", "--sampled", "--period", "0.01", "--uncertainty", "eps_M=-0.3:0.3",
                            "--uncertainty", "eps_B=-0.1:0.2", "--pareto", "2", "--pareto-max", "1", "--grid", "17"))
    assert mine["designs"] == theirs["designs"]
    assert mine["pareto"] == theirs["pareto"]
    assert mine["box"]["eps_K"] == [0.0, 0.0]  # held at the config's error
    with pytest.raises(impctl.ConfigError, match="eps_X"):
        impctl.tune({"eps_X": (0, 1)})
    with pytest.raises(impctl.ConfigError, match="accuracy = 'fast'"):
        impctl.tune(box, accuracy="fast")


def without_version(document):
    """A tune document less its version blocks (the module's and the binary's may differ in build)."""
    if isinstance(document, dict):
        return {k: without_version(v) for k, v in document.items() if k != "version"}
    if isinstance(document, list):
        return [without_version(v) for v in document]
    return document


def test_tune_on_an_arm_and_along_a_scenario_equal_the_cli_json():
    mine = impctl.tune({"eps_M": (-0.1, 0.2)}, robot="paper-two-link", at=[0.3, 1.2], axis="x,y", spread=0.3,
                       samples=50, grid=11, ranges={"P": (10, 1e5)})
    theirs = json.loads(cli("tune", "--robot", "paper-two-link", "--at", "0.3,1.2", "--axis", "x,y", "--spread", "0.3",
                            "--samples", "50", "--grid", "11", "--range", "P=10:1e5", "--uncertainty",
                            "eps_M=-0.1:0.2", "--json"))
    assert without_version(mine) == without_version(theirs)
    assert [a["axis"] for a in mine["axes"]] == ["x", "y"]
    scenario = config("paper-2d-nominal.yaml")
    mine = impctl.tune({}, along=scenario, samples=30, axis="x", grid=9, method="pb")
    theirs = json.loads(cli("tune", "--along", scenario, "--samples", "30", "--axis", "x", "--grid", "9", "--method",
                            "pb", "--json"))
    assert without_version(mine) == without_version(theirs)
    assert mine["along"] == scenario
    with pytest.raises(impctl.ConfigError, match="axis = 'q'"):
        impctl.tune({}, robot="paper-two-link", axis="x,q")
    with pytest.raises(impctl.ConfigError, match="robot = paper-two-link: conflicts with along"):
        impctl.tune({}, robot="paper-two-link", along=scenario)


def test_tune_on_a_scenario_equals_the_cli_json_with_its_validation():
    scenario = config("paper-2d-nominal.yaml")
    mine = impctl.tune({"eps_M": (-0.5, 1.0)}, scenario=scenario, set={"simulation.duration": 1.2}, validate=2, jobs=2,
                       grid=9)
    theirs = json.loads(cli("tune", "--scenario", scenario, "--set", "simulation.duration=1.2", "--uncertainty",
                            "eps_M=-0.5:1", "--validate", "2", "--jobs", "2", "--grid", "9", "--json"))
    assert without_version(mine) == without_version(theirs)
    assert [m["runs"] for m in mine["validation"]["methods"]] == [2, 2, 2]
    assert mine["scenario_keys"]["pb.p_gain"] == [d for d in mine["tune"]["designs"] if d["method"] == "PB-IC"][0]["p_gain"]
    with pytest.raises(impctl.ConfigError, match="must be eps_M with scenario"):
        impctl.tune({"eps_B": (0, 0.1)}, scenario=scenario)
    with pytest.raises(impctl.ConfigError, match=r"uncertainty = \(missing\)"):
        impctl.tune({}, scenario=scenario)
    with pytest.raises(impctl.ConfigError, match="error: validate = 1: must be 0"):  # Python's names, not --validate
        impctl.tune({"eps_M": (0, 0.1)}, scenario=scenario, validate=1)
    with pytest.raises(impctl.ConfigError, match="sampled = given: conflicts with scenario"):
        impctl.tune({"eps_M": (0, 0.1)}, scenario=scenario, sampled=True)


def test_paper_equals_the_cli():
    assert impctl.paper()["rows"] == json.loads(cli("paper", "--json"))["rows"]


def test_sweep_equals_the_cli_csv():
    s = impctl.sweep("eps_B", -0.8, 0.8, 11)
    assert s["values"].shape == (11,)
    assert s["eigenvalues"].shape == (11, 3, 4)
    assert s["methods"] == ["DB-IC", "PB-IC", "IM-IC"]
    rows = list(csv.DictReader(io.StringIO(cli("analyze", "--sweep", "eps_B=-0.8:0.8:11"))))
    assert len(rows) == 33
    for i, row in enumerate(rows):
        v, m = divmod(i, 3)
        assert float(row["eps_B"]) == s["values"][v]
        assert row["method"] == s["methods"][m]
        for k in range(4):
            z = s["eigenvalues"][v, m, k]
            assert float(row[f"lambda{k + 1}_re"]) == z.real
            assert float(row[f"lambda{k + 1}_im"]) == z.imag
        assert float(row["max_real"]) == s["max_real"][v, m]


def test_closed_loop_equals_the_json_matrices():
    a, b = impctl.closed_loop("im")
    doc = impctl.analyze()["methods"][2]
    assert a.shape == (4, 4) and b.shape == (4, 3)
    assert np.array_equal(a, np.array(doc["A"]))
    assert np.array_equal(b, np.array(doc["B"]))


def test_simulate_equals_the_cli_metrics():
    runs = impctl.simulate(config("paper-2d-double-load.yaml"))
    theirs = json.loads(cli("simulate", config("paper-2d-double-load.yaml"), "--json"))["runs"]
    assert [r.method for r in runs] == ["DB-IC", "PB-IC", "IM-IC"]
    for mine, other in zip(runs, theirs):
        assert mine.metrics == other["metrics"]
        assert mine.t.shape == (other["samples"],)


def test_simulate_time_series():
    r = impctl.simulate(config("paper-2d-nominal.yaml"), controller="im", set={"simulation.duration": 1.2})
    n = r.t.shape[0]
    assert n == 1201
    for name in ("q", "qdot", "x", "xdot", "x_model", "x0", "force", "force_measured", "tau", "reference"):
        assert getattr(r, name).shape == (n, 2), name
    assert np.allclose(np.diff(r.t), 1e-3)
    assert r.in_contact.dtype == bool and r.in_contact.any()
    # the contact force is along the wall's normal only, and never pulls
    assert np.all(r.force[:, 1] == 0.0) and np.all(r.force[:, 0] >= 0.0)
    assert r.impedance_error.max() == pytest.approx(r.metrics["peak_impedance_error"], rel=1e-12)
    # DB-IC has no task reference
    db = impctl.simulate(config("paper-2d-nominal.yaml"), controller="db", set={"simulation.duration": 0.2})
    assert np.isnan(db.reference).all()


def test_a_scenario_built_in_python():
    built = impctl.simulate({"base": config("paper-2d-nominal.yaml"), "robot": {"end_mass": 8},
                             "controller_model": {"end_mass": 4}, "simulation": {"duration": 1.2}}, controller="db")
    from_file = impctl.simulate(config("paper-2d-double-load.yaml"), controller="db", set={"simulation.duration": 1.2})
    assert built.metrics == from_file.metrics
    assert impctl.scenario_yaml(None) == impctl.scenario_yaml(config("paper-2d-nominal.yaml"))
    with pytest.raises(impctl.ConfigError) as e:
        impctl.simulate({"wall": {"stifness": 1}})
    assert "did you mean wall.stiffness?" in str(e.value)


def test_the_scene_is_the_runs():
    nominal = impctl.scene(config("paper-2d-nominal.yaml"))
    assert nominal["wall"] == {"point": [0.5, 0.0, 0.0], "normal": [1.0, 0.0, 0.0], "stiffness": 1e5, "damping": 0.0}
    assert nominal["task_axes"] == ["x", "y"]
    assert nominal["robot"]["joints"] == ["joint1", "joint2"]
    moved = impctl.scene(config("paper-2d-nominal.yaml"), set={"wall.point": [0.55, 0.1], "wall.stiffness": 2e5})
    assert moved["wall"]["point"] == [0.55, 0.1, 0.0] and moved["wall"]["stiffness"] == 2e5
    urdf = os.path.join(SOURCE, "models", "two_link.urdf")
    from_file = impctl.scene({"base": config("paper-2d-nominal.yaml"), "robot": {"model": urdf, "tip": "tip"}})
    assert from_file["robot"] == {"model": urdf, "tip": "tip", "joints": ["joint1", "joint2"]}
    assert from_file["controller_model"] == from_file["robot"]
    # every scenario has its scene: the Panda's, 7 joints and the full pose
    panda = impctl.scene(config("panda-wall.yaml"), set={"robot.model": os.path.join(SOURCE, "models", "panda.urdf"),
                                                          "robot.mjcf": os.path.join(SOURCE, "models", "panda.xml")})
    assert len(panda["robot"]["joints"]) == 7 and panda["task_axes"] == ["x", "y", "z", "rx", "ry", "rz"]
    assert panda["wall"]["point"] == [0.338, 0.0, 0.0]


def test_init_scenario_is_the_cli_init(tmp_path):
    urdf = os.path.join(SOURCE, "models", "ur5e.urdf")
    mine = impctl.init_scenario(urdf, tip="tool0")
    assert mine["text"] == cli("init", urdf, "--tip", "tool0", "-o", "-")
    assert mine["mass_translation"] >= mine["lambda_translation"] > 0
    assert len(mine["q_start"]) == 6 and mine["sigma_min"] > 0.1
    path = tmp_path / "ur5e-wall.yaml"
    path.write_text(mine["text"])
    parts = impctl.load_scenario(str(path))
    assert np.array_equal(parts.q_start, mine["q_start"])  # the pose written is the pose chosen
    softer = impctl.init_scenario(urdf, tip="tool0", frequency=10.0)
    assert "w = 10 rad/s" in softer["text"] and softer["q_start"] == mine["q_start"]
    with pytest.raises(impctl.ConfigError) as e:
        impctl.init_scenario(urdf, tip="tool0", wall_distance=-1.0)
    assert "wall_distance = -1" in str(e.value)


def test_robot_equals_the_cli_json():
    urdf = os.path.join(SOURCE, "models", "panda.urdf")
    mine = impctl.robot(urdf, tip="panda_link8", at=[0, -0.5, 0, -2, 0, 1.5, 0.8])
    theirs = json.loads(cli("robot", urdf, "--tip", "panda_link8", "--at", "0,-0.5,0,-2,0,1.5,0.8", "--json"))
    assert mine == theirs
    assert np.array(mine["J_WE"]).shape == (6, 7)
    lam = np.array(mine["task"]["lambda"])
    assert np.allclose(lam, lam.T) and np.all(np.linalg.eigvalsh(lam) > 0)
    two = impctl.robot("paper-two-link", at=np.array([0.3, 1.2]))
    assert two["task"]["axes"] == "x,y" and len(two["joints"]) == 2
    with pytest.raises(impctl.ConfigError) as e:
        impctl.robot(urdf, tip="panda_link8", at=[0, 0, 0, 0.5, 0, 1, 0])
    assert "at[4] = 0.5: must lie within panda_joint4's limits" in str(e.value)
    with pytest.raises(impctl.ConfigError) as e:
        impctl.robot(urdf)
    assert "tip = (missing)" in str(e.value)


@pytest.mark.parametrize("call, field", [
    (lambda: impctl.analyze(set={"plant.mass": -1}), "plant.mass = -1"),
    (lambda: impctl.analyze(set=["impedance.dampng=3"]), "did you mean impedance.damping?"),
    (lambda: impctl.analyze("/nonexistent.yaml"), "--config = '/nonexistent.yaml'"),
    (lambda: impctl.sweep("eps_Q", 0, 1, 3), "sweep"),
    (lambda: impctl.sweep("plant.mass", -1, 1, 3), "plant.mass = -1"),
    (lambda: impctl.closed_loop("xx"), "method = 'xx'"),
    (lambda: impctl.simulate(config("paper-2d-nominal.yaml"), controller="xx"), "controller = 'xx'"),
    (lambda: impctl.simulate(config("paper-2d-nominal.yaml"), set={"wall.stifness": 1}), "did you mean wall.stiffness?"),
    (lambda: impctl.simulate(config("paper-2d-nominal.yaml"), set={"impedance.mass": [[1, 2], [2, 1]]}), "impedance.mass"),
    (lambda: impctl.simulate("/nonexistent.yaml"), "scenario = '/nonexistent.yaml'"),
])
def test_bad_input_raises_with_the_field_named(call, field):
    with pytest.raises(impctl.ConfigError) as e:
        call()
    assert field in str(e.value)
    assert all(line.startswith("impctl: error: ") for line in str(e.value).splitlines())
    assert isinstance(e.value, ValueError)


def test_same_message_as_the_cli():
    out = subprocess.run([CLI, "analyze", "--set", "plant.mass=-1", "--set", "im.integration_step=0"], cwd=SOURCE,
                         capture_output=True, text=True)
    assert out.returncode == 2
    with pytest.raises(impctl.ConfigError) as e:
        impctl.analyze(set={"plant.mass": -1, "im.integration_step": 0})
    assert str(e.value) == out.stderr.strip()
    assert len(e.value.errors) == 2


def test_the_guard_and_an_injected_fault_from_python():
    # a NaN force reading at t = 1 s: the guard latches in that cycle and holds to the end
    r = impctl.simulate(config("guarded-nominal.yaml"), controller="pb",
                        set={"fault.kind": "nan_force", "fault.time": 1.0, "simulation.duration": 1.5})
    assert r.metrics["guard"]["fault"] == "non_finite_force"
    assert r.metrics["guard"]["fault_at"] == pytest.approx(1.0)
    onset = int(np.argmax(r.fault_injected))
    assert r.t[onset] == pytest.approx(1.0) and r.fault_injected.sum() == 1
    assert not r.holding[:onset].any() and r.holding[onset:].all()
    assert np.isnan(r.force_measured[onset]).all() and np.isfinite(r.tau).all()
    # unguarded, the same reading reaches the torque
    bare = impctl.simulate(config("guarded-nominal.yaml"), controller="pb",
                           set={"guard.enabled": False, "fault.kind": "nan_force", "simulation.duration": 1.5})
    assert bare.metrics["diverged"] and not bare.holding.any()


def test_a_discrete_time_warning_is_a_python_warning():
    with pytest.warns(RuntimeWarning, match=r"im.integration_step = 0.05: likely unstable in discrete time"):
        impctl.analyze(set={"im.integration_step": 0.05})
    with pytest.warns(RuntimeWarning, match="wall.stiffness"):
        impctl.simulate(controller="db", set={"simulation.control_period": 0.02, "simulation.duration": 0.1})
