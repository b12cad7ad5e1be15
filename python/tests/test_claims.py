"""The claims matrix (python/impctl/claims.py): part of it regenerated from runs and checked against
the committed docs/claims-matrix.json, whose rendering docs/reproduction.md and README.md carry;
its points run through `impctl sweep --points` to the same rows; the verdict rules on made-up cells."""

import json
import math
import os
import subprocess

import pytest

from impctl import claims

CLI = os.environ["IMPCTL_CLI"]
SOURCE = os.environ["IMPCTL_SOURCE_DIR"]
# the baseline, four single changes (the approach, the preload, the period, the feed-forward) and
# the first three random combinations
COLUMNS = ["baseline", "approach=2", "preload=1", "period=2", "feedforward=1"]
SAMPLE = 3
REL = 1e-6  # the golden metrics' tolerance (tests/tolerances.hpp): the runs are deterministic


@pytest.fixture(scope="module")
def committed():
    with open(os.path.join(SOURCE, "docs", "claims-matrix.json"), encoding="utf-8") as f:
        return json.load(f)


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    out = tmp_path_factory.mktemp("claims")
    columns = [p for p in claims.one_at_a_time() if p.id in COLUMNS]
    assert [p.id for p in columns] == COLUMNS
    matrix = claims.compute(SOURCE, str(out), sample_count=SAMPLE, columns=columns, log=lambda _: None)
    return out, matrix


def _close(a, b):
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return math.isclose(a, b, rel_tol=REL, abs_tol=1e-12)
    return a == b


def test_the_committed_matrix_is_what_the_runs_give(committed, regenerated):
    _, matrix = regenerated
    assert [c["id"] for c in matrix["claims"]] == [c["id"] for c in committed["claims"]]
    compared = 0
    for mine, theirs in zip(matrix["claims"], committed["claims"]):
        for column in COLUMNS:
            a, b = mine["cells"][column], theirs["cells"][column]
            assert a["holds"] == b["holds"], (mine["id"], column, a, b)
            assert a["short"] == b["short"], (mine["id"], column)
            assert set(a["values"]) == set(b["values"]), (mine["id"], column)
            for key in a["values"]:
                assert _close(a["values"][key], b["values"][key]), (mine["id"], column, key)
                compared += 1
        # the random combinations: the first three of the committed sample, held or not alike
        held = set(theirs["sample"]["holds_in"])
        for point_id in mine["sample"]["holds_in"]:
            assert point_id in held, (mine["id"], point_id)
        for n in range(1, SAMPLE + 1):
            assert (f"random-{n}" in mine["sample"]["holds_in"]) == (f"random-{n}" in held), (mine["id"], n)
    assert compared > 100
    # the joint rows: the same combinations among the first three, the same single changes
    for mine, theirs in zip(matrix["joint"], committed["joint"]):
        assert mine["claims"] == theirs["claims"]
        assert mine["cells_holding"] == [c for c in theirs["cells_holding"] if c in COLUMNS]
        assert mine["sample_holds_in"] == [p for p in theirs["sample_holds_in"]
                                           if p in {f"random-{n}" for n in range(1, SAMPLE + 1)}]


def test_the_sample_is_seeded_and_is_the_committed_one(committed):
    sample = claims.random_sample(committed["sample"]["count"], committed["sample"]["seed"])
    assert [{"id": p.id, "combination": p.combination} for p in sample] == committed["sample"]["points"]
    assert len(sample) >= 200
    other = claims.random_sample(len(sample), committed["sample"]["seed"] + 1)
    assert [p.combination for p in other] != [p.combination for p in sample]
    # every alternative of every choice is drawn
    for choice in claims.CHOICES:
        drawn = {p.combination.get(choice.key, 0) for p in sample}
        assert drawn == set(range(len(choice.alternatives))), choice.key


def test_every_single_change_is_a_column_and_sets_its_keys(committed):
    columns = claims.one_at_a_time()
    assert [c["id"] for c in committed["columns"]] == [p.id for p in columns]
    assert len(columns) == 1 + sum(len(c.alternatives) - 1 for c in claims.CHOICES)
    overlay = {p.id: claims._overlay(p.combination) for p in columns}
    assert overlay["baseline"] == {}
    assert overlay["approach=2"] == {"wall.point": [0.5, 0], "start.x": [0.4, 0], "task.depth": 0.005}
    assert overlay["wall=2"] == {"wall.point": [0.55, 0], "start.x": [0.5, 0], "task.depth": 0.005}
    assert overlay["period=1"] == {"simulation.control_period": 2e-4}
    assert overlay["feedforward=1"] == {"pb.acceleration_feedforward": False, "im.acceleration_feedforward": False}
    assert overlay["mass=1"]["controller_model.link2_com_ratio"] == 1.0


def test_the_docs_carry_the_committed_matrix(committed):
    with open(os.path.join(SOURCE, "docs", "reproduction.md"), encoding="utf-8") as f:
        doc = f.read()
    body = doc[doc.index(claims.SUMMARY_BEGIN) + len(claims.SUMMARY_BEGIN) + 1:doc.index(claims.SUMMARY_END)]
    assert body == claims.markdown(committed), "docs/reproduction.md: rerun make reproduce (python3 -m impctl.claims --docs .)"
    with open(os.path.join(SOURCE, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    body = readme[readme.index(claims.README_BEGIN) + len(claims.README_BEGIN) + 1:readme.index(claims.README_END)]
    assert body == claims.readme_summary(committed)
    for c in committed["claims"]:
        assert claims.CATEGORY[c["verdict"]["category"]] in body
        # every failing cell says why
        for column, cell in c["cells"].items():
            assert cell["holds"] or len(cell["why"]) > 20, (c["id"], column)


def test_the_points_file_through_impctl_sweep_gives_the_same_rows(regenerated, tmp_path):
    out, _ = regenerated
    csv = tmp_path / "cli.csv"
    subprocess.run([CLI, "sweep", "configs/paper-2d-double-stiffness.yaml", "--points", str(out / "points.yaml"),
                    "--csv", str(csv), "--jobs", "2"], cwd=SOURCE, check=True, capture_output=True)
    # the same engine, so the same rows; the signature names the scenario as each was given
    mine = (out / "sweep-double_stiffness.csv").read_text().splitlines()[1:]
    theirs = csv.read_text().splitlines()[1:]
    assert mine == theirs
    assert len(theirs) == 1 + 3 * (len(COLUMNS) + SAMPLE)


def _cell(holds):
    return claims.Cell(holds, "", {}, "" if holds else "because")


def test_the_verdict_rules():
    cols = [claims.Point("baseline", "as shipped", {}), claims.Point("a=1", "A one", {"a": 1}),
            claims.Point("b=1", "B one", {"b": 1})]

    def v(cells, held, total=10):
        return claims.verdict(dict(zip(["baseline", "a=1", "b=1"], map(_cell, cells))), cols, held, total)

    assert v([True, True, True], 10)["category"] == "all"
    assert v([True, True, True], 9)["category"] == "most"
    most = v([True, False, True], 5)
    assert most["category"] == "most" and "A one" in most["text"] and "B one" not in most["text"]
    named = v([False, True, False], 2)
    assert named["category"] == "named" and "A one" in named["text"] and "B one" not in named["text"]
    minority = v([True, False, True], 4)
    assert minority["category"] == "named" and "A one" in minority["text"]
    assert v([False, False, False], 0)["category"] == "refuted"
    assert v([False, False, False], 1)["category"] == "named"


def _runs(**over):
    base = {"status": "ok", "diverged_at": 0.0, "contact_losses": 0.0, "model_contact_losses": 0.0,
            "max_phase_contact_losses": 0.0, "first_contact_loss_at": 0.0, "time_out_of_contact": 0.0,
            "peak_force": 500.0, "model_peak_force": 500.0, "steady_force": 190.0, "model_steady_force": 190.0,
            "min_force_after_impact": 50.0, "rms_impedance_error": 1e-3, "peak_impedance_error": 2e-3}
    runs = {s: {m: dict(base) for m in claims.METHODS} for s in claims.SCENARIOS}
    for path, value in over.items():
        scenario, method, key = path.split("__")
        runs[scenario][method][key] = value
    return runs


def test_the_claims_predicates_on_made_up_runs():
    judge = {c.id: c.judge for c in claims.CLAIMS}
    assert judge["fig5"](_runs()).holds
    assert not judge["fig5"](_runs(double_stiffness__db__model_contact_losses=2.0)).holds
    assert judge["fig6"](_runs()).holds
    assert not judge["fig6"](_runs(double_load__im__contact_losses=1.0)).holds
    assert not judge["fig6"](_runs(double_load__im__status="diverged: speed")).holds
    # DB-IC loses contact only when it loses it more often than the ideal model
    assert not judge["fig7"](_runs()).holds
    assert judge["fig7"](_runs(double_load__db__contact_losses=2.0)).holds
    assert not judge["fig7"](_runs(double_load__db__contact_losses=2.0, double_load__db__model_contact_losses=2.0)).holds
    # make-and-break: two losses in one phase, not one per impact
    assert not judge["fig9"](_runs(double_stiffness__pb__contact_losses=2.0,
                                   double_stiffness__pb__max_phase_contact_losses=1.0)).holds
    assert judge["fig9"](_runs(double_stiffness__pb__contact_losses=2.0,
                               double_stiffness__pb__max_phase_contact_losses=2.0)).holds
    # accuracy, nominal
    assert not judge["accurate"](_runs()).holds  # a tie is not "most accurate"
    assert judge["accurate"](_runs(nominal__db__rms_impedance_error=5e-4)).holds
    assert not judge["accurate"](_runs(nominal__db__rms_impedance_error=5e-4, nominal__im__rms_impedance_error=4e-4)).holds
    assert judge["im_accuracy"](_runs(nominal__im__rms_impedance_error=5e-4)).holds
    # robustness: DB-IC's growth against its own nominal error
    grows = _runs(double_load__db__rms_impedance_error=2e-2, double_load__pb__rms_impedance_error=1e-2,
                  double_load__im__rms_impedance_error=1e-2)
    assert judge["robust"](grows).holds
    grows["nominal"]["db"]["rms_impedance_error"] = 4e-3  # DB-IC less accurate: its growth x5 < x10
    cell = judge["robust"](grows)
    assert not cell.holds and "PB-IC" in cell.why


def test_the_eigenvalue_mechanism_uses_the_scenarios_impedance_and_gains():
    import impctl
    for file in claims.SCENARIOS.values():
        text = impctl.scenario_yaml(os.path.join(SOURCE, "configs", file))
        assert "  mass: [100, 100]\n  damping: [3500, 3500]\n  stiffness: [62500, 62500]\n" in text, file
        assert "im:\n  p_gain: [0.5, 0.5]\n  d_gain: [0.1, 0.1]\n" in text, file
    assert claims.IMPEDANCE_1D == {"impedance.mass": 100.0, "impedance.damping": 3500.0, "impedance.stiffness": 62500.0}
    # the impedance's own pair: omega = 25, zeta = 0.7 (Eq. 26), by hand
    ours, model = claims.im_eigenvalues(SOURCE, 1e-3, "exact")
    assert math.isclose(model[0], -17.5) and math.isclose(model[1], 25 * math.sqrt(1 - 0.49))
    slow, _ = claims.im_eigenvalues(SOURCE, 1e-2, "exact")
    # Delta t = 10 ms moves IM-IC's pair further from the impedance's than 1 ms does
    assert abs(complex(*slow) - complex(*model)) > 5 * abs(complex(*ours) - complex(*model)) > 0
    text = claims.im_mechanism(SOURCE, {"im.integration_step": 0.01})
    assert f"{slow[0]:.2f} ± {slow[1]:.2f}i" in text and "10 ms" in text
    assert "-0.05 ± 0.71i" in claims.im_mechanism(SOURCE, {"im.acceleration_feedforward": False})


def test_bad_options_are_named_with_exit_2(tmp_path, capsys):
    assert claims.main(["--out", str(tmp_path / "x"), "--sample", "2001"]) == 2
    assert claims.main(["--out", str(tmp_path / "x"), "--jobs", "-1"]) == 2
    assert claims.main(["--out", str(tmp_path / "x"), "--sample", "0", "--docs", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "--sample = 2001: must be 0 to 2000" in err
    assert "--jobs = -1: must be 0 (every core) to 1024" in err
    assert f"--docs = {tmp_path}: must be a checkout's root" in err
    assert not (tmp_path / "x").exists()  # nothing written
