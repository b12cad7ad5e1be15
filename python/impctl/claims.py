"""The claims matrix: every claim of the paper's Sec. 5, and the 1-D claims a simulation can test,
under every choice the paper leaves open (docs/reproduction.md).

    python3 -m impctl.claims --out out/claims [--docs .] [--sample 200] [--seed 2003] [--jobs N]

The paper's three planar scenarios (configs/paper-2d-{nominal,double-load,double-stiffness}.yaml,
unchanged) are each swept over one list of points (``impctl sweep --points``): the scenario as
shipped, each open choice changed alone to each of its alternatives, and a seeded random sample
of combinations of them all. Each claim is a predicate on the runs' metrics; a cell holds or fails
with the metric that decided it and, where it fails, the mechanism read from the same runs. The
matrix is written as JSON and Markdown; with ``--docs`` the generated parts of
docs/reproduction.md and README.md and the committed docs/claims-matrix.json are rewritten too.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import os
import random
import sys
import time
from dataclasses import dataclass
from typing import Callable, Dict, List, Optional, Sequence, Tuple

from ._impctl import ran_to_the_end as _ran_to_the_end

SCENARIOS = {
    "nominal": "paper-2d-nominal.yaml",
    "double_load": "paper-2d-double-load.yaml",
    "double_stiffness": "paper-2d-double-stiffness.yaml",
}
METHODS = {"db": "DB-IC", "pb": "PB-IC", "im": "IM-IC"}
SEED = 2003
SAMPLE = 200
MAX_SAMPLE = 2000
# the shipped scenarios' geometry (configs/paper-2d-nominal.yaml): the wall x = 0.5 m, x_0 5 cm in
# front of it and 5 mm behind it
WALL_X, APPROACH, PRELOAD = 0.5, 0.05, 0.005
SLENDER = 1.0 / math.sqrt(12.0)


@dataclass
class Choice:
    """One thing the paper leaves open: its alternatives, the first as impctl's scenarios have it."""
    key: str
    label: str
    alternatives: List[Tuple[str, object]]  # (label, value); value as interpreted by _overlay


CHOICES: List[Choice] = [
    Choice("elbow", "elbow branch", [("up", "up"), ("down", "down")]),
    Choice("mass", "links' mass distribution",
           [("slender rods", (0.5, SLENDER)), ("point masses at the distal joints", (1.0, 0.0)),
            ("no rotational inertia", (0.5, 0.0))]),
    Choice("wall", "wall's position", [("x = 0.50 m", 0.50), ("x = 0.45 m", 0.45), ("x = 0.55 m", 0.55)]),
    Choice("approach", "approach distance", [("5 cm", 0.05), ("2 cm", 0.02), ("10 cm", 0.10)]),
    Choice("preload", "preload depth", [("5 mm", 0.005), ("2 mm", 0.002), ("10 mm", 0.010)]),
    Choice("period", "control period", [("1 ms", 1e-3), ("0.2 ms", 2e-4), ("10 ms", 1e-2)]),
    Choice("delay", "computation delay", [("none", 0), ("1 sample", 1)]),
    Choice("im_step", "IM-IC's Δt", [("the control period", 0.0), ("10 ms", 0.01)]),
    Choice("predictor", "IM-IC's prediction", [("exact", "exact"), ("Euler", "euler")]),
    Choice("feedforward", "inner loop's acceleration feed-forward", [("with", True), ("without", False)]),
    Choice("filter", "force sensor's low-pass", [("none", 0.0), ("100 Hz", 100.0), ("20 Hz", 20.0)]),
    Choice("gravity", "gravity", [("none (a horizontal plane)", False), ("a vertical plane", True)]),
]
CHOICE = {c.key: c for c in CHOICES}


def _overlay(combination: Dict[str, int]) -> Dict[str, object]:
    """The scenario keys that give a combination (choice -> alternative index; missing: the first).

    The geometry is one overlay: the wall at x_w, x_0 starting at x_w - approach (start.x) and going
    the preload beyond the wall (task.depth), whichever of the three is changed. Mass distribution and gravity change the true arm
    and the arm the controllers believe alike (no model error beyond the scenario's own). The inner
    loop's feed-forward is PB-IC's and IM-IC's alike (one servo)."""
    def value(key):
        return CHOICE[key].alternatives[combination.get(key, 0)][1]
    o: Dict[str, object] = {}
    if combination.get("elbow", 0):
        o["start.elbow"] = value("elbow")
    if combination.get("mass", 0):
        com, gyration = value("mass")
        for arm in ("robot", "controller_model"):
            for link in ("link1", "link2"):
                o[f"{arm}.{link}_com_ratio"] = com
                o[f"{arm}.{link}_gyration_ratio"] = gyration
    if any(combination.get(k, 0) for k in ("wall", "approach", "preload")):
        x_w = value("wall")
        o["wall.point"] = [x_w, 0]
        o["start.x"] = [round(x_w - value("approach"), 12), 0]
        o["task.depth"] = value("preload")
    if combination.get("period", 0):
        o["simulation.control_period"] = value("period")
    if combination.get("delay", 0):
        o["simulation.computation_delay"] = value("delay")
    if combination.get("im_step", 0):
        o["im.integration_step"] = value("im_step")
    if combination.get("predictor", 0):
        o["im.predictor"] = value("predictor")
    if combination.get("feedforward", 0):
        o["pb.acceleration_feedforward"] = value("feedforward")
        o["im.acceleration_feedforward"] = value("feedforward")
    if combination.get("filter", 0):
        o["sensor.cutoff_hz"] = value("filter")
    if combination.get("gravity", 0):
        o["robot.gravity"] = [0, -9.81]
        o["controller_model.gravity"] = [0, -9.81]
    return o


@dataclass
class Point:
    id: str                      # "baseline", "approach=2", "random-17"
    label: str
    combination: Dict[str, int]  # choice -> alternative index (0 omitted)


def one_at_a_time() -> List[Point]:
    """The scenario as shipped, then each choice's each other alternative alone (the matrix's columns)."""
    points = [Point("baseline", "impctl's choices (the scenario as shipped)", {})]
    for c in CHOICES:
        for i, (label, _) in enumerate(c.alternatives[1:], start=1):
            points.append(Point(f"{c.key}={i}", f"{c.label}: {label}", {c.key: i}))
    return points


def random_sample(count: int, seed: int) -> List[Point]:
    """`count` combinations, each choice drawn uniformly and independently among its alternatives.
    Drawn with random.Random(seed).random() only, whose sequence Python keeps across versions."""
    rng = random.Random(seed)
    points = []
    for n in range(count):
        combination = {}
        for c in CHOICES:
            i = min(len(c.alternatives) - 1, int(rng.random() * len(c.alternatives)))
            if i:
                combination[c.key] = i
        label = "; ".join(f"{CHOICE[k].label}: {CHOICE[k].alternatives[i][0]}" for k, i in combination.items())
        points.append(Point(f"random-{n + 1}", label or "impctl's choices", combination))
    return points


def _yaml_value(v: object) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, list):
        return "[" + ", ".join(_yaml_value(x) for x in v) + "]"
    return str(v)


def points_yaml(points: Sequence[Point]) -> str:
    """The points file of ``impctl sweep --points`` (docs/sweeps.md)."""
    lines = ["# The claims matrix's points (python3 -m impctl.claims): the scenario as shipped, each open",
             "# choice alone, then the seeded random combinations. Each point's keys overlay the scenario."]
    for p in points:
        lines.append(f"- label: {json.dumps(p.id)}")
        for key, value in _overlay(p.combination).items():
            lines.append(f"  {key}: {_yaml_value(value)}")
    return "\n".join(lines) + "\n"


# --- the runs ---------------------------------------------------------------------------------

Runs = Dict[str, Dict[str, Dict[str, object]]]  # scenario -> method key -> metrics


def _parse_rows(header: str, rows: Sequence[str]) -> Dict[str, Runs]:
    """point label -> scenario-less runs: method key -> metrics (numbers as floats)."""
    names = header.split(",")
    out: Dict[str, Dict[str, Dict[str, object]]] = {}
    text_columns = {"point", "method", "label", "status", "fault"}
    for values in csv.reader(io.StringIO("\n".join(rows))):
        row = dict(zip(names, values))
        metrics = {}
        start = names.index("status")
        for name in names[start:]:
            v = row[name]
            metrics[name] = v if name in text_columns else (float(v) if v else float("nan"))
        out.setdefault(row["label"], {})[row["method"]] = metrics
    return out


def run_points(src: str, points: Sequence[Point], out_dir: str, jobs: int = 0, client=None,
               log: Callable[[str], None] = print) -> Tuple[Dict[str, Runs], List[str]]:
    """Sweeps each scenario over the points; writes points.yaml and one CSV per scenario (the files
    `impctl sweep` writes) into out_dir. Returns point id -> scenario -> method -> metrics, and the
    `impctl sweep` commands that give the same CSVs."""
    from .sweeps import sweep_scenarios
    os.makedirs(out_dir, exist_ok=True)
    points_path = os.path.join(out_dir, "points.yaml")
    _write(points_path, points_yaml(points))
    by_point: Dict[str, Runs] = {p.id: {} for p in points}
    commands = []
    for name, file in SCENARIOS.items():
        started = time.monotonic()
        scenario = os.path.join(src, "configs", file)
        table = sweep_scenarios(scenario, points=points_path, jobs=jobs, client=client)
        csv_path = os.path.join(out_dir, f"sweep-{name}.csv")
        _write(csv_path, table.csv())
        commands.append(f"impctl sweep configs/{file} --points {points_path} --csv {csv_path}")
        for label, runs in _parse_rows(table.header, table.rows).items():
            by_point[label][name] = runs
        log(f"impctl claims: {file}: {len(points)} points x 3 methods in {time.monotonic() - started:.1f} s")
    return by_point, commands


def _write(path: str, text: str) -> None:
    """Whole or not at all (the report's writer: a temporary file beside it, synced, renamed)."""
    from .report import _write_whole
    _write_whole(path, lambda f: f.write(text))


# --- the claims -------------------------------------------------------------------------------

@dataclass
class Cell:
    holds: bool
    decided_by: str               # the metric that decided, in words, with its value
    values: Dict[str, float]      # the numbers behind it (compared by the tests)
    why: str = ""                 # where it fails: the mechanism, from the runs
    short: str = ""               # the deciding number, for the matrix's cell


def _mm(x: float) -> str:
    return f"{1e3 * x:.3f} mm" if math.isfinite(x) else "∞"


def _ok(m) -> bool:
    # the run went to its end: "ok", or a status that names its fault or its distance from the
    # model (the claims judge those by their numbers)
    return _ran_to_the_end(m["status"])


def _diverged(name: str, m) -> str:
    return f"{name} diverged at {m['diverged_at']:.3f} s ({m['status']})"


def _losses_text(name: str, m) -> str:
    text = (f"{name} lost contact {int(m['contact_losses'])} times (at most {int(m['max_phase_contact_losses'])} "
            f"in one contact phase, the first at {m['first_contact_loss_at']:.3f} s), out of contact "
            f"{m['time_out_of_contact']:.3f} s; its peak force {m['peak_force']:.0f} N against the ideal "
            f"model's {m['model_peak_force']:.0f} N")
    if m["model_contact_losses"] > 0:
        text += (f"; the ideal model itself lost contact {int(m['model_contact_losses'])} times: the choice makes "
                 f"the impact harder than the desired impedance holds (outside Fig. 5's premise)")
    return text


def keeps_contact(method: str, scenario: str):
    name = METHODS[method]

    def judge(runs: Runs) -> Cell:
        m = runs[scenario][method]
        losses = int(m["contact_losses"])
        values = {"contact_losses": losses, "model_contact_losses": int(m["model_contact_losses"]),
                  "time_out_of_contact": m["time_out_of_contact"], "peak_force": m["peak_force"],
                  "min_force_after_impact": m["min_force_after_impact"]}
        if not _ok(m):
            return Cell(False, f"{name} diverged", values, _diverged(name, m), "div.")
        holds = losses == 0
        decided = f"{name} {losses} contact losses"
        if holds:
            decided += f" (its force after the impacts at least {m['min_force_after_impact']:.0f} N)"
        return Cell(holds, decided, values, "" if holds else _losses_text(name, m), str(losses))
    return judge


def model_keeps_contact(runs: Runs) -> Cell:
    nominal, stiff = runs["nominal"]["db"], runs["double_stiffness"]["db"]
    a, b = int(nominal["model_contact_losses"]), int(stiff["model_contact_losses"])
    values = {"model_contact_losses_nominal": a, "model_contact_losses_double_stiffness": b,
              "model_peak_force_nominal": nominal["model_peak_force"],
              "model_peak_force_double_stiffness": stiff["model_peak_force"]}
    holds = a == 0 and b == 0
    why = ""
    short = f"{a}/{b}"
    if not holds:
        parts = []
        for walls, n, m in (("1e5", a, nominal), ("2e5", b, stiff)):
            if n:
                parts.append(f"on the {walls} N/m wall the ideal impedance lost contact {n} times, its impact's peak "
                             f"force {m['model_peak_force']:.0f} N against a steady {m['model_steady_force']:.0f} N: "
                             f"its rebound from the impact carries it out of the wall")
        why = "; ".join(parts)
    return Cell(holds, f"model {a} / {b} contact losses (1e5 / 2e5 N/m)", values, why, short)


def db_loses_contact(runs: Runs) -> Cell:
    m = runs["double_load"]["db"]
    losses, model = int(m["contact_losses"]), int(m["model_contact_losses"])
    values = {"contact_losses": losses, "model_contact_losses": model, "peak_force": m["peak_force"],
              "model_peak_force": m["model_peak_force"], "rms_impedance_error": m["rms_impedance_error"],
              "min_force_after_impact": m["min_force_after_impact"]}
    if not _ok(m):
        return Cell(False, "DB-IC diverged", values, _diverged("DB-IC", m) + ", not a temporary loss of contact",
                    "div.")
    holds = losses > model
    why = ""
    if not holds and losses == 0:
        harder = ("the under-compensated load makes it hit harder" if m["peak_force"] > m["model_peak_force"]
                  else "it hits no harder than the ideal model")
        why = (f"DB-IC kept contact: after each impact its force stayed above {m['min_force_after_impact']:.0f} N "
               f"(steady {m['steady_force']:.0f} N); {harder} (peak force {m['peak_force']:.0f} N against the "
               f"ideal model's {m['model_peak_force']:.0f} N, peak error {_mm(m['peak_impedance_error'])}) but its "
               f"rebound does not reach the wall's surface")
    elif not holds:
        why = (f"DB-IC lost contact {losses} times, no more than the ideal model itself ({model}): the bounce is "
               f"the desired impedance's, not the load error's")
    return Cell(holds, f"DB-IC {losses} contact losses (model {model})", values, why, f"{losses} ({model})")


def pb_makes_and_breaks(runs: Runs) -> Cell:
    m = runs["double_stiffness"]["pb"]
    most = int(m["max_phase_contact_losses"])
    values = {"max_phase_contact_losses": most, "contact_losses": int(m["contact_losses"]),
              "rms_impedance_error": m["rms_impedance_error"], "peak_impedance_error": m["peak_impedance_error"],
              "min_force_after_impact": m["min_force_after_impact"]}
    if not _ok(m):
        return Cell(False, "PB-IC diverged", values, _diverged("PB-IC", m), "div.")
    holds = most >= 2
    why = ""
    if not holds:
        if int(m["contact_losses"]) == 0:
            why = (f"PB-IC never lost contact: after each impact its force stayed above "
                   f"{m['min_force_after_impact']:.0f} N (steady {m['steady_force']:.0f} N), with the robot within "
                   f"{_mm(m['peak_impedance_error'])} of the ideal model (RMS {_mm(m['rms_impedance_error'])})")
        else:
            why = (f"PB-IC lost contact {int(m['contact_losses'])} times but never twice in one contact phase (one "
                   f"rebound per impact, the first at {m['first_contact_loss_at']:.3f} s; the ideal model "
                   f"{int(m['model_contact_losses'])}): a bounce, not the sustained make-and-break of Fig. 9")
    return Cell(holds, f"PB-IC at most {most} losses in a contact phase", values, why, str(most))


def _rms(runs: Runs, scenario: str) -> Dict[str, float]:
    return {k: (runs[scenario][k]["rms_impedance_error"] if _ok(runs[scenario][k]) else math.inf) for k in METHODS}


def db_most_accurate(runs: Runs) -> Cell:
    e = _rms(runs, "nominal")
    best = min(e, key=lambda k: e[k])
    holds = e["db"] < e["pb"] and e["db"] < e["im"]
    values = {f"rms_{k}": v for k, v in e.items()}
    text = " / ".join(f"{_mm(e[k])}" for k in METHODS)
    why = ""
    if not holds:
        if not math.isfinite(e["db"]):
            why = _diverged("DB-IC", runs["nominal"]["db"])
        else:
            why = f"{METHODS[best]} is more accurate: RMS {_mm(e[best])} against DB-IC's {_mm(e['db'])}"
    other = min(e["pb"], e["im"])
    ratio = e["db"] / other if math.isfinite(other) and other > 0 else 0.0
    return Cell(holds, f"RMS error DB / PB / IM {text}", values, why, f"{ratio:.2f}")


def im_more_accurate_than_pb(runs: Runs) -> Cell:
    e = _rms(runs, "nominal")
    holds = e["im"] < e["pb"]
    values = {"rms_im": e["im"], "rms_pb": e["pb"]}
    why = ""
    if not holds:
        why = (_diverged("IM-IC", runs["nominal"]["im"]) if not math.isfinite(e["im"]) else
               f"PB-IC's RMS {_mm(e['pb'])} is at most IM-IC's {_mm(e['im'])}")
    ratio = e["im"] / e["pb"] if math.isfinite(e["pb"]) and e["pb"] > 0 else math.inf
    return Cell(holds, f"RMS error IM {_mm(e['im'])}, PB {_mm(e['pb'])}", values, why, f"{ratio:.2f}")


def db_least_robust(runs: Runs) -> Cell:
    """Robustness as the growth of each method's impedance error when its model is wrong (the
    doubled load), relative to its own error with the right model: the accuracy each loses to
    the model error, in units of the accuracy it has."""
    nominal, loaded = _rms(runs, "nominal"), _rms(runs, "double_load")
    growth = {k: (loaded[k] / nominal[k] if math.isfinite(loaded[k]) and nominal[k] > 0 else math.inf)
              for k in METHODS}
    added = {k: loaded[k] - nominal[k] for k in METHODS}
    most_robust = min(growth, key=lambda k: growth[k])
    holds = growth["db"] > growth["pb"] and growth["db"] > growth["im"]
    values = {**{f"growth_{k}": v for k, v in growth.items()}, **{f"added_{k}": v for k, v in added.items()}}
    text = " / ".join(f"×{growth[k]:.1f}" for k in METHODS)
    why = ""
    if not holds:
        worst = max((k for k in METHODS if k != "db"), key=lambda k: growth[k])
        why = (f"{METHODS[worst]}'s error grows ×{growth[worst]:.1f} under the doubled load, DB-IC's ×"
               f"{growth['db']:.1f} (RMS {_mm(nominal[worst])} → {_mm(loaded[worst])} against "
               f"{_mm(nominal['db'])} → {_mm(loaded['db'])})")
    others = max(growth["pb"], growth["im"])
    return Cell(holds, f"error growth DB / PB / IM {text} (most robust: {METHODS[most_robust]})", values, why,
                f"{growth['db']:.0f}/{others:.0f}")


@dataclass
class Claim:
    id: str
    source: str        # where the paper says it
    text: str          # what it says
    test: str          # how impctl tests it
    judge: Callable[[Runs], Cell]


CLAIMS: List[Claim] = [
    Claim("fig5", "Fig. 5", "the ideal model keeps contact, on the nominal and on the stiffer wall",
          "model_contact_losses = 0 in the nominal and the double-stiffness scenarios", model_keeps_contact),
    Claim("fig6", "Fig. 6", "IM-IC keeps contact under a doubled load",
          "IM-IC's contact_losses = 0, double load", keeps_contact("im", "double_load")),
    Claim("fig7", "Fig. 7", "DB-IC loses contact under a doubled load",
          "DB-IC's contact_losses > the ideal model's, double load", db_loses_contact),
    Claim("fig8", "Fig. 8", "IM-IC keeps contact on a wall twice as stiff",
          "IM-IC's contact_losses = 0, double stiffness", keeps_contact("im", "double_stiffness")),
    Claim("fig9", "Fig. 9", "PB-IC makes and breaks contact on a wall twice as stiff",
          "PB-IC's max_phase_contact_losses ≥ 2, double stiffness", pb_makes_and_breaks),
    Claim("accurate", "Sec. 3, Table 1; Sec. 6", "DB-IC is the most accurate when its model is right",
          "DB-IC's RMS impedance error below PB-IC's and IM-IC's, nominal", db_most_accurate),
    Claim("im_accuracy", "Sec. 4.3; Sec. 6", "IM-IC is more accurate than PB-IC",
          "IM-IC's RMS impedance error below PB-IC's, nominal", im_more_accurate_than_pb),
    Claim("robust", "Sec. 3.4; Sec. 6", "DB-IC is the least robust to a model error; the inner-loop methods more",
          "DB-IC's RMS error grows most (double load over nominal, each method against itself)", db_least_robust),
]


# Eq. 26's impedance per axis and Eq. 27's IM-IC gains, as every paper-2d scenario has them
# (python/tests/test_claims.py checks them against the scenario): the 1-D analysis of IM-IC's
# loop with them gives the eigenvalues behind an IM-IC accuracy verdict
IMPEDANCE_1D = {"impedance.mass": 100.0, "impedance.damping": 3500.0, "impedance.stiffness": 62500.0}
IM_GAINS = {"im.p_gain": 0.5, "im.d_gain": 0.1}


def _pair_text(ev) -> str:
    re_, im_ = ev
    return f"{re_:.2f} ± {abs(im_):.2f}i"


def im_eigenvalues(src: str, step: float, predictor: str) -> Tuple[List[float], List[float]]:
    """IM-IC's own eigenvalue pair in the 1-D analysis (docs/analysis-1d.md, Table 1's loop) with
    Eq. 26's impedance, Eq. 27's gains, Δt = step and the predictor; and the impedance's pair."""
    from . import analyze
    r = analyze(os.path.join(src, "configs", "paper-1d.yaml"),
                set={**IMPEDANCE_1D, **IM_GAINS, "im.integration_step": step, "im.predictor": predictor})
    model = r["model"]["eigenvalues"]
    im = next(m for m in r["methods"] if m["key"] == "im")
    own = [e for e in im["eigenvalues"] if min(abs(complex(*e) - complex(*m)) for m in model) > 1e-9]
    own = own or im["eigenvalues"]
    return max(own, key=lambda e: e[1]), max(model, key=lambda e: e[1])


def im_mechanism(src: str, overlay: Dict[str, object]) -> str:
    """Why IM-IC's accuracy changes under a choice, from the 1-D analysis of its loop."""
    if overlay.get("im.acceleration_feedforward") is False:
        p, d = IM_GAINS["im.p_gain"], IM_GAINS["im.d_gain"]
        root = complex(-d / 2, math.sqrt(max(0.0, p - d * d / 4)))
        return (f"without the feed-forward IM-IC's inner loop is its PD alone, s² + {d} s + {p} = 0 (Eq. 27's "
                f"gains): poles {root.real:.2f} ± {root.imag:.2f}i, against the impedance's "
                f"{_pair_text(im_eigenvalues(src, 1e-3, 'exact')[1])}, so the robot barely follows its reference")
    period = float(overlay.get("simulation.control_period", 1e-3))
    step = float(overlay.get("im.integration_step", 0.0)) or period
    predictor = str(overlay.get("im.predictor", "exact"))
    shipped, model = im_eigenvalues(src, 1e-3, "exact")
    here, _ = im_eigenvalues(src, step, predictor)
    return (f"in the 1-D analysis of IM-IC's loop (Eq. 26's impedance, Eq. 27's gains) Δt = {1e3 * step:g} ms "
            f"({predictor}) moves its pair to {_pair_text(here)}, from {_pair_text(shipped)} at 1 ms, against the "
            f"impedance's {_pair_text(model)}")


# the paper's contrasts: claims that its figures show together
JOINT = [
    (("fig6", "fig7"), "Figs. 6 and 7 together: under the doubled load IM-IC keeps contact and DB-IC loses it"),
    (("fig8", "fig9"), "Figs. 8 and 9 together: on the stiffer wall IM-IC keeps contact and PB-IC makes and breaks it"),
    (("fig5", "fig6", "fig7", "fig8", "fig9"), "all of Sec. 5 at once (Figs. 5-9)"),
]

# --- the matrix -------------------------------------------------------------------------------

def verdict(cells: Dict[str, Cell], columns: Sequence[Point], sample_holds: int, sample_total: int) -> Dict[str, str]:
    """The headline: "all" (every cell and every combination holds), "most" (the shipped scenario
    holds and at least half the combinations do), "named" (holds only under the choices named), or
    "refuted" (no cell and no combination holds)."""
    labels = {p.id: p.label for p in columns}
    holding = [p for p in cells if cells[p].holds]
    failing = [p for p in cells if not cells[p].holds]
    fraction = sample_holds / sample_total if sample_total else 0.0
    share = f"{sample_holds} of {sample_total} combinations ({100 * fraction:.0f} %)"
    if not failing and sample_holds == sample_total:
        return {"category": "all", "text": f"holds in all choices (every single change, {share})"}
    if not holding and sample_holds == 0:
        return {"category": "refuted", "text": f"refuted: holds under no choice tried (0 of {sample_total} combinations)"}
    if cells["baseline"].holds and fraction >= 0.5:
        return {"category": "most", "text": f"holds in most choices ({share}); "
                + ("fails under " + "; ".join(labels[p] for p in failing) if failing
                   else "every single change holds it, some combinations do not")}
    if not cells["baseline"].holds:
        named = [labels[p] for p in holding]
        return {"category": "named", "text": "holds only under named choices: "
                + ("; ".join(named) if named else "no single change, only some combinations") + f" ({share})"}
    return {"category": "named", "text": f"holds at impctl's choices but in a minority of combinations ({share}); "
            f"fails under " + "; ".join(labels[p] for p in failing)}


def conditional(claim_holds: Dict[str, bool], sample: Sequence[Point]) -> Dict[str, Dict[str, List[int]]]:
    """Within the random sample: for each choice and alternative, [holds, of] combinations."""
    table: Dict[str, Dict[str, List[int]]] = {}
    for c in CHOICES:
        table[c.key] = {label: [0, 0] for label, _ in c.alternatives}
    for p in sample:
        for c in CHOICES:
            label = c.alternatives[p.combination.get(c.key, 0)][0]
            table[c.key][label][1] += 1
            table[c.key][label][0] += 1 if claim_holds[p.id] else 0
    return table


def _finite(v):
    """JSON has no infinity: a diverged run's numbers are null."""
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: _finite(x) for k, x in v.items()}
    return v


def build_matrix(by_point: Dict[str, Runs], columns: Sequence[Point], sample: Sequence[Point], seed: int,
                 commands: Sequence[str], src: Optional[str] = None) -> dict:
    claims = []
    for claim in CLAIMS:
        cells = {p.id: claim.judge(by_point[p.id]) for p in columns}
        if claim.id == "im_accuracy" and src is not None:
            for p in columns:
                if not cells[p.id].holds:
                    cells[p.id].why += "; " + im_mechanism(src, _overlay(p.combination))
        base = cells.get("baseline")
        for pid, c in cells.items():
            if pid != "baseline" and base is not None and not c.holds and c.values == base.values:
                c.why = ("the same runs, to the last digit, as the scenario as shipped: this choice does not touch "
                         "the method the claim is about")
        sample_cells = {p.id: claim.judge(by_point[p.id]) for p in sample}
        held = sum(c.holds for c in sample_cells.values())
        claims.append({
            "id": claim.id, "source": claim.source, "text": claim.text, "test": claim.test,
            "cells": {k: _finite(vars(c)) for k, c in cells.items()},
            "sample": {"holds": held, "total": len(sample),
                       "fraction": held / len(sample) if sample else 0.0,
                       "holds_in": [p.id for p in sample if sample_cells[p.id].holds],
                       "by_choice": conditional({k: c.holds for k, c in sample_cells.items()}, sample)},
            "verdict": verdict(cells, columns, held, len(sample)),
        })
    joint = []
    by_id = {c["id"]: c for c in claims}
    for ids, text in JOINT:
        held_cells = [p.id for p in columns if all(by_id[i]["cells"][p.id]["holds"] for i in ids)]
        held_sample = [p.id for p in sample if all(p.id in by_id[i]["sample"]["holds_in"] for i in ids)]
        joint.append({"claims": list(ids), "text": text, "cells_holding": held_cells,
                      "sample_holds": len(held_sample), "sample_holds_in": held_sample})
    return {
        "about": "impctl's claims matrix (python3 -m impctl.claims); docs/reproduction.md explains it",
        "scenarios": {k: f"configs/{v}" for k, v in SCENARIOS.items()},
        "choices": [{"key": c.key, "label": c.label, "alternatives": [a for a, _ in c.alternatives]} for c in CHOICES],
        "columns": [{"id": p.id, "label": p.label, "overlay": _overlay(p.combination)} for p in columns],
        "sample": {"seed": seed, "count": len(sample),
                   "points": [{"id": p.id, "combination": p.combination} for p in sample]},
        "commands": list(commands),
        "claims": claims,
        "joint": joint,
    }


def compute(src: str, out_dir: str, sample_count: int = SAMPLE, seed: int = SEED, jobs: int = 0,
            columns: Optional[Sequence[Point]] = None, client=None, log: Callable[[str], None] = print) -> dict:
    """The matrix: the one-at-a-time columns (or those given) and `sample_count` random combinations."""
    columns = list(columns) if columns is not None else one_at_a_time()
    sample = random_sample(sample_count, seed)
    by_point, commands = run_points(src, columns + sample, out_dir, jobs=jobs, client=client, log=log)
    return build_matrix(by_point, columns, sample, seed, commands, src)


# --- rendering --------------------------------------------------------------------------------

SUMMARY_BEGIN = "<!-- claims-matrix: begin (python3 -m impctl.claims writes this part) -->"
SUMMARY_END = "<!-- claims-matrix: end -->"
README_BEGIN = "<!-- claims-summary: begin (python3 -m impctl.claims writes this part) -->"
README_END = "<!-- claims-summary: end -->"
CATEGORY = {"all": "holds in all choices", "most": "holds in most", "named": "holds only under named choices",
            "refuted": "refuted"}


def _cell_text(cell: dict) -> str:
    return ("✓ " if cell["holds"] else "✗ ") + cell["short"]


def markdown(matrix: dict) -> str:
    """The generated part of docs/reproduction.md: the verdicts, the matrix, and why each cell fails."""
    columns = matrix["columns"]
    n = matrix["sample"]["count"]
    out = []
    out.append("### The verdicts\n")
    out.append("| claim | the paper | impctl's test | verdict | holding: as shipped and the single changes | "
               "holding: random combinations |")
    out.append("|---|---|---|---|---|---|")
    for c in matrix["claims"]:
        held = sum(1 for v in c["cells"].values() if v["holds"])
        out.append(f"| {c['id']} ({c['source']}) | {c['text']} | {c['test']} | **{CATEGORY[c['verdict']['category']]}** "
                   f"| {held} of {len(columns)} | {c['sample']['holds']} of {n} ({100 * c['sample']['fraction']:.0f} %) |")
    out.append("")
    for c in matrix["claims"]:
        out.append(f"- **{c['id']}**: {c['verdict']['text']}.")
    out.append("")
    out.append("The paper's figures also claim things together:\n")
    labels = {col["id"]: col["label"] for col in columns}
    for j in matrix["joint"]:
        cells = "; ".join(labels[i] for i in j["cells_holding"]) or "none"
        out.append(f"- {j['text']}: in {j['sample_holds']} of {n} random combinations; as shipped or under a single "
                   f"change: {cells}.")
    out.append("")
    out.append("### The matrix: each choice changed alone\n")
    out.append("✓ holds, ✗ fails, beside the number that decided: fig5 the ideal model's contact losses on the "
               "nominal / the stiffer wall; fig6 and fig8 IM-IC's contact losses; fig7 DB-IC's contact losses (the "
               "ideal model's); fig9 PB-IC's most losses in one contact phase; accurate DB-IC's RMS error over the "
               "better of the others'; im_accuracy IM-IC's RMS error over PB-IC's; robust DB-IC's error growth "
               "(double load over nominal) / the larger of the others'. Each cell's whole record is in "
               "`docs/claims-matrix.json`.\n")
    out.append("| choice | " + " | ".join(c["id"] for c in matrix["claims"]) + " |")
    out.append("|---|" + "---|" * len(matrix["claims"]))
    for col in columns:
        out.append(f"| {col['label']} | " + " | ".join(_cell_text(c["cells"][col["id"]]) for c in matrix["claims"]) + " |")
    out.append("")
    out.append(f"### The random sample: {n} combinations (seed {matrix['sample']['seed']})\n")
    out.append("For each claim that does not hold everywhere, the share of the combinations that hold it, "
               "split by the alternative of the choice that splits it most:\n")
    for c in matrix["claims"]:
        if c["verdict"]["category"] == "all":
            continue
        key, parts = _most_telling(c["sample"]["by_choice"])
        if key is None:
            continue
        label = next(ch["label"] for ch in matrix["choices"] if ch["key"] == key)
        text = ", ".join(f"{a}: {h} of {t}" for a, (h, t) in parts.items())
        out.append(f"- **{c['id']}** by {label}: {text}.")
    out.append("")
    out.append("### Why the failing cells fail\n")
    for c in matrix["claims"]:
        failing = [(col, c["cells"][col["id"]]) for col in columns if not c["cells"][col["id"]]["holds"]]
        if not failing:
            continue
        out.append(f"**{c['id']}** ({c['text']}):\n")
        for col, cell in failing:
            out.append(f"- {col['label']}: {cell['why']}.")
        out.append("")
    out.append("Regenerate: `make reproduce` (or `python3 -m impctl.claims --out out/claims --docs .`); the sweeps:\n")
    out.append("```")
    out.extend(matrix["commands"])
    out.append("```")
    return "\n".join(out) + "\n"


def _most_telling(by_choice: dict) -> Tuple[Optional[str], dict]:
    """The choice whose alternatives' shares of holding combinations differ most."""
    best, spread = None, -1.0
    for key, parts in by_choice.items():
        shares = [h / t for h, t in parts.values() if t]
        if len(shares) >= 2 and max(shares) - min(shares) > spread:
            best, spread = key, max(shares) - min(shares)
    return best, (by_choice[best] if best else {})


def readme_summary(matrix: dict) -> str:
    lines = []
    for c in matrix["claims"]:
        lines.append(f"- {c['text'][0].upper() + c['text'][1:]} ({c['source']}): {c['verdict']['text']}.")
    for j in matrix["joint"]:
        lines.append(f"- {j['text']}: in {j['sample_holds']} of {matrix['sample']['count']} random combinations.")
    return "\n".join(lines) + "\n"


def replace_between(text: str, begin: str, end: str, body: str, where: str) -> str:
    a, b = text.find(begin), text.find(end)
    if a < 0 or b < a:
        raise SystemExit(f"impctl claims: {where} has no '{begin}' ... '{end}' part to write")
    return text[:a + len(begin)] + "\n" + body + text[b:]


def portable(matrix: dict) -> dict:
    """The matrix as committed: the commands with the repository's relative paths."""
    m = dict(matrix)
    m["commands"] = [f"impctl sweep configs/{file} --points out/claims/points.yaml --csv out/claims/sweep-{name}.csv"
                     for name, file in SCENARIOS.items()]
    return m


def write_docs(matrix: dict, docs_root: str) -> None:
    m = portable(matrix)
    _write(os.path.join(docs_root, "docs", "claims-matrix.json"), json.dumps(m, indent=1, sort_keys=False) + "\n")
    for path, begin, end, body in (
            (os.path.join(docs_root, "docs", "reproduction.md"), SUMMARY_BEGIN, SUMMARY_END, markdown(m)),
            (os.path.join(docs_root, "README.md"), README_BEGIN, README_END, readme_summary(m))):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        _write(path, replace_between(text, begin, end, body, path))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m impctl.claims", description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/claims", help="output folder (default out/claims)")
    parser.add_argument("--docs", default=None, help="a checkout's root: rewrite its docs/claims-matrix.json and "
                                                     "the generated parts of docs/reproduction.md and README.md")
    parser.add_argument("--sample", type=int, default=SAMPLE, help=f"random combinations (default {SAMPLE})")
    parser.add_argument("--seed", type=int, default=SEED, help=f"their seed (default {SEED})")
    parser.add_argument("--jobs", type=int, default=0, help="threads (default: every core)")
    args = parser.parse_args(argv)
    # a bound on the work: 2000 combinations are 2219 points x 3 scenarios x 3 methods, about
    # 20000 runs of the 4 s task (about ten minutes on two cores)
    errors = []
    if not 0 <= args.sample <= MAX_SAMPLE:
        errors.append(f"--sample = {args.sample}: must be 0 to {MAX_SAMPLE} (the random combinations)")
    if not 0 <= args.jobs <= 1024:
        errors.append(f"--jobs = {args.jobs}: must be 0 (every core) to 1024")
    if args.docs is not None and not os.path.isfile(os.path.join(args.docs, "docs", "reproduction.md")):
        errors.append(f"--docs = {args.docs}: must be a checkout's root (it has no docs/reproduction.md)")
    for e in errors:
        print(f"impctl claims: error: {e}", file=sys.stderr)
    if errors:
        return 2
    from .report import _source_dir
    src = _source_dir()
    started = time.monotonic()
    points = len(one_at_a_time()) + args.sample
    print(f"impctl claims: {points} points x {len(SCENARIOS)} scenarios x {len(METHODS)} methods = "
          f"{points * len(SCENARIOS) * len(METHODS)} runs", flush=True)
    try:
        matrix = compute(src, args.out, args.sample, args.seed, args.jobs,
                         log=lambda line: print(line, flush=True))
        _write(os.path.join(args.out, "matrix.json"), json.dumps(matrix, indent=1) + "\n")
        _write(os.path.join(args.out, "matrix.md"), markdown(matrix))
        if args.docs:
            write_docs(matrix, args.docs)
    except OSError as e:  # a full disk, a folder that cannot be written: named, exit 3 as the CLI's
        print(f"impctl claims: error: {e.filename or args.out}: could not be written: {e.strerror}", file=sys.stderr)
        return 3
    for c in matrix["claims"]:
        print(f"{c['id']:12s} {c['verdict']['text']}")
    print(f"impctl claims: the scenarios as shipped, {len(matrix['columns']) - 1} single changes and {args.sample} combinations x 3 scenarios in "
          f"{time.monotonic() - started:.1f} s; the matrix in {args.out}/matrix.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
