"""The report generator on a shortened configuration: the page, its figures, and its numbers
against the command line's JSON."""

import html
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

CLI = os.environ["IMPCTL_CLI"]
SOURCE = os.environ["IMPCTL_SOURCE_DIR"]


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    subprocess.run([sys.executable, "-m", "impctl.report", "--out", str(out), "--quick"], cwd=SOURCE, check=True,
                   capture_output=True, text=True)
    with open(out / "report.json", encoding="utf-8") as f:
        data = json.load(f)
    with open(out / "index.html", encoding="utf-8") as f:
        page = f.read()
    return out, data, page


def cli(*args):
    return json.loads(subprocess.run([CLI, *args], cwd=SOURCE, capture_output=True, text=True, check=True).stdout)


def test_every_named_figure_exists_and_is_an_image(report):
    out, data, page = report
    named = set(re.findall(r'(?:src|href)="([^"]+\.(?:png|svg))"', page))
    assert len(named) >= 2 * 10
    assert named == set(data["figures"])
    for name in named:
        path = out / name
        assert path.is_file(), name
        if name.endswith(".png"):
            with open(path, "rb") as f:
                head = f.read(24)
            assert head[:8] == b"\x89PNG\r\n\x1a\n", name
            width, height = struct.unpack(">II", head[16:24])
            assert width > 300 and height > 200, name
        else:
            root = ET.parse(path).getroot()
            assert root.tag.endswith("svg"), name


def test_tables_equal_the_cli_json(report):
    out, data, page = report
    assert data["paper"] == cli("paper", "--json")["rows"]
    assert data["analyze"]["methods"] == cli("analyze", "--json")["methods"]
    for scenario, runs in data["scenarios"].items():
        theirs = cli("simulate", os.path.join("configs", scenario), "--json", "--set", "simulation.duration=2.1")
        for run in theirs["runs"]:
            assert runs[run["method"]] == run["metrics"], (scenario, run["method"])
    # and the page shows them
    for row in data["paper"]:
        assert html.escape(row["impctl"]) in page
    db = data["analyze"]["methods"][0]["robustness"]["eps_B"]
    assert f"{db['upper']:.4f}" in page
    assert data["table2_all_agree"]


def test_claims_and_provenance(report):
    out, data, page = report
    # the claims matrix: the committed one (make reproduce passes its own), every verdict shown
    with open(os.path.join(SOURCE, "docs", "claims-matrix.json"), encoding="utf-8") as f:
        matrix = json.load(f)
    assert data["claims_matrix"]["verdicts"] == {c["id"]: c["verdict"] for c in matrix["claims"]}
    assert "Every claim under every choice: the claims matrix" in page
    for c in matrix["claims"]:
        assert html.escape(c["verdict"]["text"]) in page, c["id"]
        for column, cell in c["cells"].items():
            if not cell["holds"]:
                assert html.escape(cell["why"]) in page, (c["id"], column)
    assert "claims-matrix-fractions.svg" in data["figures"] or "claims-matrix-fractions.png" in data["figures"]
    claims = {c["figure"]: c for c in data["claims"]}
    assert set(claims) == {"Fig. 5", "Fig. 6", "Fig. 7", "Fig. 8", "Fig. 9"}
    assert claims["Fig. 5"]["holds_as_printed"] and claims["Fig. 8"]["holds_as_printed"]
    assert claims["Fig. 7"]["holds"] and not claims["Fig. 7"]["holds_as_printed"]
    assert claims["Fig. 9"]["holds"] and not claims["Fig. 9"]["holds_as_printed"]
    assert data["impctl"]["commit"] in page
    assert len(data["errata"]) >= 10
    assert "paper-2d-double-load-fast-approach.yaml" in page


def test_the_sampled_data_and_tuning_section(report):
    out, data, page = report
    # the sampled loops are the CLI's
    theirs = cli("analyze", "--json", "--sampled", "--period", "0.001")["sampled"]
    assert data["sampled"]["0.001"] == theirs
    # the conclusions are computed: each names its figures, and the robustness order holds at 1 ms
    claims = data["sampled_claims"]
    assert len(claims) == 6
    assert any(c[0] == "1 ms" and c[1].startswith("robustness") and c[2] == "holds" for c in claims)
    # the Pareto front: monotone for each method, and every design on it proven
    assert set(data["tune"]) == {"continuous", "sampled, T = 10 ms", "sampled, T = 1 ms"}
    for label, doc in data["tune"].items():
        assert len(doc["pareto"]) == 3, label
        for k in (1, 2):
            found = [p["designs"][k] for p in doc["pareto"] if p["designs"][k]["found"]]
            assert found, label
            assert all(d["proof"]["stable"] for d in found)
            accuracies = [d["accuracy"] for d in found]
            assert accuracies == sorted(accuracies), (label, accuracies)
    assert "pareto-front.png" in data["figures"]
    assert "Which of the 1-D conclusions survive sampling" in page


def test_the_guard_section(report):
    out, data, page = report
    faults = data["guard_faults"]
    assert set(faults) == {"nan_force", "force_spike", "stuck_force", "stale", "nan_velocity", "dropped_cycles",
                           "time_jump"}
    assert {m["fault"] for m in faults["nan_force"].values()} == {"non_finite_force"}
    assert all(m["fault"] != "none" for runs in faults.values() for m in runs.values())
    assert data["guard_nan_force_unguarded"]["diverged"]
    assert "guard-nan-force.png" in data["figures"]
    # the same numbers as the CLI
    theirs = cli("simulate", os.path.join("configs", "guarded-nominal.yaml"), "--json", "--set", "fault.kind=stale",
                 "--set", "fault.time=1", "--set", "simulation.duration=1.5")
    for run in theirs["runs"]:
        assert faults["stale"][run["method"]] == run["metrics"]["guard"]


def test_headless_browser_screenshot(report, tmp_path):
    chromium = shutil.which("chromium")
    if chromium is None:
        pytest.skip("Chromium is not installed (apt-get install chromium): no screenshot test")
    out, _, _ = report
    shot = tmp_path / "report.png"
    subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                    "--disable-component-update", "--disable-sync", "--no-first-run",
                    f"--user-data-dir={tmp_path / 'profile'}", f"--screenshot={shot}", "--window-size=1200,3000",
                    (out / "index.html").as_uri()], check=True, capture_output=True, timeout=120)
    with open(shot, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert shot.stat().st_size > 20000  # a rendered page, not a blank one


def test_the_panda_section_shows_guarded_and_unguarded_runs(report):
    # issue 34: every Panda table says whether the guard was on, and shows both
    out, data, page = report
    model = os.path.join(SOURCE, "models", "panda.urdf")
    for name in ("panda-wall.yaml", "panda-wall-heavy-tool.yaml", "panda-wall-stiff.yaml"):
        for key, guard in (("panda", "true"), ("panda_unguarded", "false")):
            theirs = cli("simulate", os.path.join("configs", name), "--json", "--set", "simulation.duration=2.2",
                         "--set", f"robot.model={model}", "--set", f"guard.enabled={guard}")
            for run in theirs["runs"]:
                assert data[key][name][run["method"]] == run["metrics"], (name, guard, run["method"])
    assert data["panda_unguarded"]["panda-wall.yaml"]["DB-IC"]["guard"]["rate_limited_cycles"] == 0
    assert data["panda"]["panda-wall.yaml"]["DB-IC"]["guard"]["rate_limited_cycles"] > 0
    assert "<th>guard</th>" in page and "contact-phase.png" in data["figures"]


def test_the_contact_phase_figure_of_docs_simulation_md_is_made_by_its_tool(tmp_path):
    png = tmp_path / "contact-phase.png"
    subprocess.run([sys.executable, os.path.join(SOURCE, "tools", "contact-phase-figure.py"), str(png)], cwd=SOURCE,
                   check=True, capture_output=True, text=True)
    with open(png, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    assert struct.unpack(">II", head[16:24])[0] > 800
