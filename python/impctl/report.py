"""The reproduction report: every result of Valency & Zacksenhouse (2003) beside impctl's.

    python3 -m impctl.report --out out/report [--quick]

The report is `index.html`, with its figures (PNG and SVG) beside it and no network use. Every
number in it comes from this run, through the same library as the `impctl` command line. The
numbers in the tables are also written to `report.json`, which the tests compare with the
command line's JSON.
"""

from __future__ import annotations

import argparse
import datetime
import html
import json
import os
import re
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import impctl  # noqa: E402

METHODS = ["DB-IC", "PB-IC", "IM-IC"]
COLORS = {"DB-IC": "#d62728", "PB-IC": "#1f77b4", "IM-IC": "#2ca02c", "model": "#555555"}


def _source_dir() -> str:
    here = os.path.dirname(os.path.abspath(__file__))
    for candidate in (os.environ.get("IMPCTL_SOURCE_DIR", ""), os.getcwd(), os.path.join(here, "..", "..", "..")):
        if candidate and os.path.isfile(os.path.join(candidate, "configs", "paper-2d-nominal.yaml")):
            return os.path.abspath(candidate)
    raise SystemExit("impctl.report: cannot find configs/paper-2d-nominal.yaml; run from the repository root "
                     "or set IMPCTL_SOURCE_DIR")


def draw_contact_phase(axes, run, title: str, phase: int = 0) -> None:
    """One inside phase of a run along the wall's normal (task axis 0), as docs/simulation.md defines
    the contact metrics: top, x_0, the robot and the ideal model against the wall; bottom, the force
    on the wall. Shaded: the inside phase (x_0 beyond the wall), darker its hold (x_0 at full depth),
    hatched the steady force's window (the hold's last quarter). Marked: each contact -> free
    transition, a loss (x) in the hold, a planned departure (o) outside it. The phases are the
    run's own (SimulationResult.phases), not re-derived here; the wall normal is task axis 0 (x)."""
    top, bottom = axes
    wall_x = float(np.median(run.x0[:, 0] - run.x0_depth))  # x_0's depth is (p_0 - p_wall) . n, n = x
    p = run.phases[phase]
    t = run.t
    dt = t[1] - t[0]
    margin = max(10, (p["end"] - p["begin"]) // 8)
    lo, hi = max(0, p["begin"] - margin), min(len(t), p["end"] + margin)
    w = slice(lo, hi)
    for a in (top, bottom):
        a.axvspan(t[p["begin"]], t[p["end"] - 1] + dt, color="#e8e8e8", lw=0, label="x₀ beyond the wall")
        a.axvspan(t[p["hold_begin"]], t[p["hold_end"] - 1] + dt, color="#c8d8f0", lw=0, label="the hold (full depth)")
        n = p["hold_end"] - p["hold_begin"]
        a.axvspan(t[p["hold_end"] - n // 4], t[p["hold_end"] - 1] + dt, facecolor="none", edgecolor="#4a6fa5",
                  hatch="///", lw=0, label="steady-force window")
        a.grid(alpha=0.3)
    mm = 1e3
    top.plot(t[w], mm * (run.x0[w, 0] - wall_x), "k--", lw=1.2, label="x₀")
    top.plot(t[w], mm * (run.x_model[w, 0] - wall_x), "-", color=COLORS["model"], lw=1.4, label="ideal model")
    top.plot(t[w], mm * (run.x[w, 0] - wall_x), "-", color=COLORS[run.method], lw=1.0, label=run.method)
    top.axhline(0.0, color="k", lw=0.8)
    depth = mm * float(np.max(run.x0_depth[p["begin"]:p["end"]]))
    top.set_ylim(-0.8 * depth, 1.25 * depth)  # the wall's neighbourhood: x_0's depth, the robot's penetration
    top.set_ylabel("along the normal, beyond the wall [mm]")
    top.set_title(title, fontsize=9)
    bottom.plot(t[w], run.force_model[w, 0], "-", color=COLORS["model"], lw=1.4, label="ideal model")
    bottom.plot(t[w], run.force[w, 0], "-", color=COLORS[run.method], lw=1.0, label=run.method)
    left = np.flatnonzero(run.in_contact[lo:hi - 1] & ~run.in_contact[lo + 1:hi]) + lo + 1
    hold = (left >= p["hold_begin"]) & (left < p["hold_end"])
    bottom.plot(t[left[hold]], np.zeros(hold.sum()), "x", color="#b00", ms=9, mew=2, label="a loss (in the hold)")
    bottom.plot(t[left[~hold]], np.zeros((~hold).sum()), "o", mfc="none", color="#333", ms=8,
                label="a planned departure")
    bottom.set_ylabel("force on the wall along its normal [N]")
    bottom.set_xlabel("time [s]")


def contact_phase_figure(nominal, heavy):
    """docs/simulation.md's figure: the first phase of the Panda's nominal and heavy-tool runs
    (DB-IC, unguarded): a departure on the ramp out, and a rebound in the hold."""
    fig, axes = plt.subplots(2, 2, figsize=(12, 6.5), sharex=True)
    draw_contact_phase(axes[:, 0], nominal, "nominal: it leaves on the ramp out, before x₀ crosses the wall (no loss)")
    draw_contact_phase(axes[:, 1], heavy, "tool twice as heavy as believed: it rebounds in the hold (a loss)")
    axes[0][0].legend(fontsize=7, loc="lower center", ncol=2)
    axes[1][0].legend(fontsize=7, loc="upper right")
    fig.suptitle("One contact phase of configs/panda-wall.yaml, DB-IC unguarded: what the contact metrics count",
                 fontsize=10)
    fig.tight_layout()
    return fig


class Report:
    def __init__(self, out_dir: str, quick: bool, claims: str | None = None):
        self.out = out_dir
        self.quick = quick
        self.claims_path = claims
        self.src = _source_dir()
        self.sections: list[str] = []
        self.figures: list[str] = []
        self.data: dict = {}
        self.started = time.monotonic()

    # helpers ------------------------------------------------------------------------------
    def config(self, name: str) -> str:
        return os.path.join(self.src, "configs", name)

    def progress(self, what: str) -> None:
        print(f"impctl report: {what} ({time.monotonic() - self.started:.1f} s)", flush=True)

    def figure(self, fig, name: str, caption: str) -> None:
        for ext in ("png", "svg"):
            _write_whole(os.path.join(self.out, f"{name}.{ext}"),
                         lambda f, ext=ext: fig.savefig(f, format=ext, dpi=120, bbox_inches="tight"), binary=True)
        plt.close(fig)
        self.figures += [f"{name}.png", f"{name}.svg"]
        self.sections.append(
            f'<figure><img src="{name}.png" alt="{html.escape(caption)}">'
            f'<figcaption>{html.escape(caption)} (<a href="{name}.svg">SVG</a>)</figcaption></figure>')

    def table(self, header: list[str], rows: list[list[object]], cls: str = "") -> None:
        head = "".join(f"<th>{html.escape(str(h))}</th>" for h in header)
        body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in row) + "</tr>" for row in rows)
        self.sections.append(f'<table class="{cls}"><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>')

    def heading(self, text: str, level: int = 2) -> None:
        self.sections.append(f"<h{level}>{html.escape(text)}</h{level}>")

    def para(self, text: str) -> None:
        self.sections.append(f"<p>{text}</p>")

    # the 1-D analysis -----------------------------------------------------------------------
    def one_d(self) -> None:
        self.progress("the 1-D analysis")
        self.heading("1. The linear one-dimensional analysis (Sec. 3, 4.3)")
        paper = impctl.paper()
        self.data["paper"] = paper["rows"]
        self.heading("Table 1, Eqs. 11-15 and 24: the paper against impctl", 3)
        self.para("<i>agrees</i>: impctl's value rounds to the digits the paper prints. The Eq. 24 variants "
                  "show what each reading of the paper gives (see the errata).")
        self.table(["source", "quantity", "paper", "impctl", "agrees", "note"],
                   [[r["source"], r["quantity"], r["paper"], r["impctl"],
                     "-" if r["agrees"] is None else ("yes" if r["agrees"] else "NO"), r["note"]]
                    for r in paper["rows"]])

        report = impctl.analyze()
        self.data["analyze"] = report
        self.heading("Stable intervals of each model error alone", 3)
        rows = []
        for m in report["methods"]:
            cells = [m["method"]]
            for axis in ("eps_M", "eps_B", "eps_K"):
                iv = m["robustness"][axis]
                lo = ("(" if iv["lower_end"] != "search_range" else "[") + f"{iv['lower']:.4f}"
                hi = f"{iv['upper']:.4f}" + (")" if iv["upper_end"] != "search_range" else "]")
                cells.append(f"{lo}, {hi}")
            cells.append(f"{m['accuracy']['eigen_distance']:.3f}")
            rows.append(cells)
        self.table(["method", "eps_M", "eps_B", "eps_K", "|λ0 − λm| [1/s]"], rows)
        self.para("( or ): stability is lost there (for ε<sub>M</sub>, −1: the estimated mass reaches zero); "
                  "[ or ]: the end of the search range [−5, 5]. Closed form; a bisection on the numerical "
                  "eigenvalues agrees to 1e-9 (tests/test_robustness.cpp).")

        # Table 2: closed form against the eigenvalues of the composed loops
        self.heading("Table 2 checked", 3)
        plant = report["config"]["plant"]
        zp, wp = plant["zeta"], plant["omega"]
        rows = []
        checks = []
        for eps in (-0.5, 0.3):
            for axis in ("eps_M", "eps_B", "eps_K"):
                perturbed = impctl.analyze(set={f"errors.{axis}": eps})
                for nominal, m in zip(report["methods"], perturbed["methods"]):
                    z0, w0 = nominal["controller"]["zeta"], nominal["controller"]["omega"]
                    if axis == "eps_M":
                        zeta, w2 = np.sqrt(1 + eps) * z0, (1 + eps) * w0 ** 2
                    elif axis == "eps_B":
                        zeta, w2 = (1 - zp * wp / (z0 * w0) * eps) * z0, w0 ** 2
                    else:
                        ratio = 1 - wp ** 2 / w0 ** 2 * eps
                        w2 = ratio * w0 ** 2
                        zeta = z0 / np.sqrt(ratio) if ratio > 0 else float("nan")
                    got_z, got_w2 = m["controller"]["zeta"], m["controller"]["omega_sq"]
                    ok = abs(got_w2 - w2) <= 1e-9 * max(1, abs(w2)) and (
                        got_z is None or np.isnan(zeta) or abs(got_z - zeta) <= 1e-9 * max(1, abs(zeta)))
                    checks.append(ok)
                    rows.append([f"{axis} = {eps}", m["method"], f"{zeta:.6f}", "-" if got_z is None else f"{got_z:.6f}",
                                 f"{w2:.4f}", f"{got_w2:.4f}", "yes" if ok else "NO"])
        self.data["table2_all_agree"] = all(checks)
        self.table(["error", "method", "ζ (Table 2)", "ζ (eigenvalues)", "ω² (Table 2)", "ω² (eigenvalues)", "agree"],
                   rows)

        self.heading("Errata", 3)
        errata = self.errata()
        self.data["errata"] = errata
        self.sections.append("<ul>" + "".join(f"<li>{html.escape(e)}</li>" for e in errata) + "</ul>")
        self.para("The corrected forms and the reasons are in docs/paper-errata.md.")

        # Fig. 2
        self.progress("Fig. 2")
        n = 41 if self.quick else 161
        sweep = impctl.sweep("eps_B", -0.8, 0.8, n)
        self.data["fig2"] = {"values": sweep["values"].tolist(), "count": n}
        fig, ax = plt.subplots(figsize=(7.5, 5))
        ax.axvline(0.0, color="k", lw=0.8)
        ax.text(1.0, 0.97, "stability boundary", rotation=90, va="top", ha="left", fontsize=8,
                transform=ax.get_xaxis_transform())
        nominal_index = int(np.argmin(np.abs(sweep["values"])))
        for k, m in enumerate(sweep["methods"]):
            z = sweep["eigenvalues"][:, k, 2:]  # the controller pair
            for j in range(2):
                ax.plot(z[:, j].real, z[:, j].imag, "-", color=COLORS[m], lw=1.5, label=m if j == 0 else None)
            ax.plot(z[nominal_index].real, z[nominal_index].imag, "s", color=COLORS[m], ms=8, mfc="none", mew=2)
        zm = sweep["eigenvalues"][nominal_index, 0, :2]
        ax.plot(zm.real, zm.imag, "x", color=COLORS["model"], ms=9, mew=2, label="desired impedance (Eq. 9)")
        ax.set_xlim(-120, 30)
        ax.set_ylim(-70, 70)
        ax.set_xlabel("real part [1/s]")
        ax.set_ylabel("imaginary part [1/s]")
        ax.set_title("Fig. 2 redrawn: the controller's eigenvalues as ε_B sweeps [−0.8, 0.8]")
        ax.legend(loc="lower left", fontsize=8)
        ax.grid(alpha=0.3)
        self.figure(fig, "fig2-eigenvalue-loci",
                    f"Fig. 2: the controller pair of each method as the damping error ε_B sweeps [−0.8, 0.8] "
                    f"({n} values); squares: ε_B = 0. Right of the vertical line the loop is unstable. The "
                    f"left branches leave the plot (real roots down to about −220 1/s for PB-IC).")

    def wall_x(self, scenario: str) -> float:
        # the wall's point, from the run's scene (its normal is +x in every shipped scenario)
        return float(self.data["scene"][scenario]["wall"]["point"][0])

    def errata(self) -> list[str]:
        path = os.path.join(self.src, "docs", "paper-errata.md")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        return [re.sub(r"[*`]", "", m) for m in re.findall(r"^\*\*(E\d+\.[^*]+)\*\*", text, flags=re.M)]

    # the 2-D simulations --------------------------------------------------------------------
    def two_d(self) -> None:
        self.heading("2. The planar contact task (Sec. 5, Figs. 4-9)")
        self.para("The arm of Eq. 25 against a wall, each controller with its own model of the arm, beside the "
                  "ideal impedance against the same wall (the model trajectory of Fig. 5). impctl's choices for "
                  "what the paper leaves open, and the experiments behind the variant scenarios, are in "
                  "docs/reproduction.md.")
        quick = {"simulation.duration": 2.1} if self.quick else None
        scenarios = ["paper-2d-nominal.yaml", "paper-2d-double-load.yaml", "paper-2d-double-stiffness.yaml",
                     "paper-2d-double-load-fast-approach.yaml", "paper-2d-double-stiffness-servo.yaml"]
        runs = {}
        for s in scenarios:
            self.progress(f"simulating {s}")
            runs[s] = {r.method: r for r in impctl.simulate(self.config(s), set=quick)}
        self.data["scenarios"] = {s: {m: r.metrics for m, r in rs.items()} for s, rs in runs.items()}
        self.data["scenario_yaml"] = {s: impctl.scenario_yaml(self.config(s), set=quick) for s in scenarios}
        self.data["scene"] = {s: impctl.scene(self.config(s), set=quick) for s in scenarios}

        claims = [
            ("Fig. 5", "the model keeps contact and settles on the force", "paper-2d-nominal.yaml", "model",
             lambda m: m["model_contact_losses"] == 0),
            ("Fig. 6", "IM-IC, double load: slight deviation, keeps contact", "paper-2d-double-load-fast-approach.yaml",
             "IM-IC", lambda m: m["contact_losses"] == 0),
            ("Fig. 7", "DB-IC, double load: loses contact for a while", "paper-2d-double-load-fast-approach.yaml",
             "DB-IC", lambda m: m["contact_losses"] > 0),
            ("Fig. 8", "IM-IC, double stiffness: keeps contact", "paper-2d-double-stiffness.yaml", "IM-IC",
             lambda m: m["contact_losses"] == 0),
            ("Fig. 9", "PB-IC, double stiffness: contact instability", "paper-2d-double-stiffness-servo.yaml",
             "PB-IC", lambda m: m["contact_losses"] >= 2),
        ]
        as_printed = {"Fig. 6": "paper-2d-double-load.yaml", "Fig. 7": "paper-2d-double-load.yaml",
                      "Fig. 9": "paper-2d-double-stiffness.yaml"}
        rows = []
        claim_data = []
        for fig, text, scenario, method, holds in claims:
            metrics = runs[scenario]["DB-IC" if method == "model" else method].metrics
            printed = as_printed.get(fig, scenario)
            printed_metrics = runs[printed]["DB-IC" if method == "model" else method].metrics
            ok_printed = holds(printed_metrics)
            ok = holds(metrics)
            verdict = "reproduced" if ok_printed else ("reproduced with the variant" if ok else "not reproduced")
            losses = metrics["model_contact_losses"] if method == "model" else metrics["contact_losses"]
            rows.append([fig, text, method, printed, "yes" if ok_printed else "no", scenario, losses,
                         f"{1e3 * metrics['rms_impedance_error']:.3f}", f"{metrics['peak_force']:.1f}", verdict])
            claim_data.append({"figure": fig, "method": method, "as_printed_scenario": printed,
                               "holds_as_printed": ok_printed, "scenario": scenario, "holds": ok,
                               "contact_losses": losses, "rms_impedance_error": metrics["rms_impedance_error"],
                               "peak_force": metrics["peak_force"]})
        self.data["claims"] = claim_data
        self.heading("The claims", 3)
        self.table(["figure", "the paper says", "method", "scenario as printed", "holds", "scenario that shows it",
                    "contact losses", "rms error [mm]", "peak force [N]", "verdict"], rows)

        self.claims_matrix()

        self.heading("Metrics of every scenario", 3)
        rows = []
        for s in scenarios:
            for m in METHODS:
                x = runs[s][m].metrics
                rows.append([s, m, f"{1e3 * x['rms_impedance_error']:.3f}", f"{1e3 * x['peak_impedance_error']:.3f}",
                             x["contact_losses"], f"{x['time_out_of_contact']:.3f}", f"{x['peak_force']:.1f}",
                             f"{x['steady_force']:.1f}", x["status"]])
        self.table(["scenario", "method", "rms err [mm]", "peak err [mm]", "losses", "time out [s]", "peak F [N]",
                    "steady F [N]", "status"], rows)

        self.progress("Figs. 5-9")
        figs = [
            ("fig5-model", "Fig. 5: the model trajectory", "paper-2d-nominal.yaml", ["model"]),
            ("fig6-imic-double-load", "Fig. 6: IM-IC, double load (variant: 10 cm approach, Δt = 10 ms)",
             "paper-2d-double-load-fast-approach.yaml", ["IM-IC"]),
            ("fig7-dbic-double-load", "Fig. 7: DB-IC, double load (variant: 10 cm approach)",
             "paper-2d-double-load-fast-approach.yaml", ["DB-IC"]),
            ("fig7-as-printed", "Fig. 7 as printed: DB-IC, double load, the chosen approach",
             "paper-2d-double-load.yaml", ["DB-IC"]),
            ("fig8-imic-double-stiffness", "Fig. 8: IM-IC, double wall stiffness", "paper-2d-double-stiffness.yaml",
             ["IM-IC"]),
            ("fig9-pbic-double-stiffness", "Fig. 9: PB-IC, double wall stiffness (variant: no acceleration feed-forward)",
             "paper-2d-double-stiffness-servo.yaml", ["PB-IC"]),
            ("fig9-as-printed", "Fig. 9 as printed: PB-IC with Eq. 5's feed-forward, double wall stiffness",
             "paper-2d-double-stiffness.yaml", ["PB-IC"]),
        ]
        for name, title, scenario, methods in figs:
            self.contact_figure(name, title, scenario, runs[scenario], methods)

    def claims_matrix(self) -> None:
        """The claims matrix (python/impctl/claims.py): make reproduce computes it into out/claims and
        passes it here; otherwise the committed docs/claims-matrix.json, which the tests regenerate."""
        from . import claims as cm
        path = self.claims_path or os.path.join(self.src, "docs", "claims-matrix.json")
        with open(path, encoding="utf-8") as f:
            matrix = json.load(f)
        self.data["claims_matrix"] = {"source": os.path.relpath(path, self.src) if path.startswith(self.src) else path,
                                      "verdicts": {c["id"]: c["verdict"] for c in matrix["claims"]}}
        columns = matrix["columns"]
        n = matrix["sample"]["count"]
        self.heading("Every claim under every choice: the claims matrix", 3)
        self.para(f"Each claim is a predicate on the runs' metrics, judged on the three paper scenarios as shipped, "
                  f"under each open choice changed alone ({len(columns) - 1} single changes), and on {n} random "
                  f"combinations of them all (seed {matrix['sample']['seed']}), from impctl sweep --points runs "
                  f"({html.escape(self.data['claims_matrix']['source'])}; docs/reproduction.md explains the choices "
                  f"and the predicates).")
        rows = []
        for c in matrix["claims"]:
            held = sum(1 for v in c["cells"].values() if v["holds"])
            rows.append([f"{c['source']}: {c['text']}", c["test"], cm.CATEGORY[c["verdict"]["category"]],
                         f"{held} of {len(columns)}", f"{c['sample']['holds']} of {n}", c["verdict"]["text"]])
        self.table(["claim", "test", "verdict", "as shipped and single changes", "random combinations", "in full"],
                   rows)
        header = ["claim"] + [col["id"] for col in columns]
        rows = [[c["id"]] + [cm._cell_text(c["cells"][col["id"]]) for col in columns] for c in matrix["claims"]]
        self.table(header, rows, cls="matrix")
        self.para("Columns: " + "; ".join(f"{html.escape(col['id'])} = {html.escape(col['label'])}" for col in columns)
                  + ". Each cell is ✓ (holds) or ✗ (fails) with the number that decided it (docs/reproduction.md "
                    "names it for each claim).")
        fig, ax = plt.subplots(figsize=(9, 3.2))
        ids = [c["id"] for c in matrix["claims"]]
        ax.bar(ids, [100 * c["sample"]["fraction"] for c in matrix["claims"]], color="#777777")
        ax.set_ylabel(f"% of {n} random combinations")
        ax.set_ylim(0, 105)
        ax.set_title("How often each claim holds over the open choices")
        self.figure(fig, "claims-matrix-fractions", f"The share of the {n} random combinations of the open choices "
                    "in which each claim holds.")
        self.heading("Why the failing cells fail", 4)
        items = []
        for c in matrix["claims"]:
            for col in columns:
                cell = c["cells"][col["id"]]
                if not cell["holds"]:
                    items.append(f"<li><b>{html.escape(c['id'])}</b>, {html.escape(col['label'])}: "
                                 f"{html.escape(cell['why'])}</li>")
        self.sections.append("<ul>" + "".join(items) + "</ul>")

    def contact_figure(self, name, title, scenario, runs, methods) -> None:
        wall_x = self.wall_x(scenario)
        fig, (ax, af) = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [1, 1.6]})
        ref = runs["DB-IC"]
        ax.axvspan(wall_x, wall_x + 0.05, color="#dddddd", zorder=0)
        ax.axvline(wall_x, color="k", lw=1)
        ax.plot(ref.x0[:, 0], ref.x0[:, 1], ":", color="#999999", lw=1, label="virtual trajectory x₀")
        ax.plot(ref.x_model[:, 0], ref.x_model[:, 1], "--", color=COLORS["model"], lw=1.5, label="ideal model")
        af.plot(ref.t, ref.force_model[:, 0], "--", color=COLORS["model"], lw=1.5, label="ideal model")
        for m in methods:
            if m == "model":
                continue
            r = runs[m]
            ax.plot(r.x[:, 0], r.x[:, 1], "-", color=COLORS[m], lw=1.2, label=m)
            af.plot(r.t, r.force[:, 0], "-", color=COLORS[m], lw=1.2, label=m)
        ax.set_xlim(min(ref.x0[:, 0].min(), ref.x[:, 0].min()) - 0.02, wall_x + 0.03)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title("path (wall shaded)")
        ax.legend(fontsize=7, loc="upper left")
        ax.grid(alpha=0.3)
        af.set_xlabel("time [s]")
        af.set_ylabel("contact force on the wall [N]")
        af.set_title("contact force")
        af.legend(fontsize=7)
        af.grid(alpha=0.3)
        fig.suptitle(f"{title}  ({scenario})", fontsize=10)
        self.figure(fig, name, f"{title}. Left: the end-effector path against the wall (x = 0.5 m); right: the "
                               f"normal contact force against time. Scenario {scenario}.")

    # the dilemma itself ---------------------------------------------------------------------
    def trade_off(self) -> None:
        self.heading("3. What the paper lacks: the trade-off, drawn")
        self.progress("the trade-off (1-D)")
        points = {"DB-IC": [], "PB-IC": [], "IM-IC (gains, Δt = 10 ms)": [], "IM-IC (Δt, Eq. 23 gains)": []}
        wide = {"robustness.range": [-5, 50]}
        base = impctl.analyze(set=wide)["methods"]
        points["DB-IC"].append(_robust_accuracy(base[0]))
        settling = np.geomspace(0.05, 2.0, 8 if self.quick else 25)
        for ts in settling:
            w = 4.6 / (0.7 * ts)
            r = impctl.analyze(set={**wide, "pb.p_gain": w * w, "pb.d_gain": 2 * 0.7 * w})["methods"][1]
            points["PB-IC"].append(_robust_accuracy(r) + (f"t_s = {ts:.2f} s",))
        for d in np.linspace(0.0, 300.0, 8 if self.quick else 31):
            r = impctl.analyze(set={**wide, "im.d_gain": float(d)})["methods"][2]
            points["IM-IC (gains, Δt = 10 ms)"].append(_robust_accuracy(r) + (f"D = {d:.0f}",))
        for dt in np.geomspace(1e-4, 2e-2, 6 if self.quick else 21):
            r = impctl.analyze(set={**wide, "im.integration_step": float(dt)})["methods"][2]
            points["IM-IC (Δt, Eq. 23 gains)"].append(_robust_accuracy(r) + (f"Δt = {dt:.4f} s",))
        self.data["trade_off_1d"] = {k: [list(p[:3]) for p in v] for k, v in points.items()}
        fig, (ax, ak) = plt.subplots(1, 2, figsize=(12, 5))
        styles = {"DB-IC": ("*", COLORS["DB-IC"]), "PB-IC": ("o-", COLORS["PB-IC"]),
                  "IM-IC (gains, Δt = 10 ms)": ("^-", COLORS["IM-IC"]), "IM-IC (Δt, Eq. 23 gains)": ("v--", "#8c564b")}
        for label, pts in points.items():
            xs = [p[0] for p in pts]
            ys = [p[1] for p in pts]
            style, color = styles[label]
            ax.plot(xs, ys, style, color=color, ms=12 if label == "DB-IC" else 4, label=label)
            ak.plot(xs, [p[2] for p in pts], style, color=color, ms=12 if label == "DB-IC" else 4, label=label)
        for a in (ax, ak):
            a.set_xscale("symlog", linthresh=1.0)
            a.set_xlabel("accuracy loss |λ₀ − λm| [1/s]")
            a.grid(alpha=0.3, which="both")
        ak.set_yscale("log")
        ak.set_ylabel("robustness: largest tolerated stiffness error ε_K")
        ak.set_title("stiffness error")
        ax.set_ylabel("robustness: largest tolerated damping error ε_B")
        ax.set_title("damping error")
        ax.legend(fontsize=8)
        fig.suptitle("The accuracy/robustness dilemma, 1-D (Sec. 3.5 plant and impedance; |λ₀ − λm|: distance of "
                     "the controller pair from the impedance's)", fontsize=10)
        self.figure(fig, "trade-off-1d",
                    "Robustness (the largest damping and stiffness errors each method tolerates; the "
                    "stiffness search range is widened to [−5, 50]) against accuracy. PB-IC over its settling time t_s (ζ = 0.7, Eq. 13's rule), IM-IC "
                    "over D_IM (P_IM = 13, Δt = 10 ms) and over Δt (Eq. 23's gains), and DB-IC's single point. "
                    "Up is more robust, left is more accurate.")

        self.progress("the trade-off (simulation)")
        loads = np.array([4.0, 6.0, 8.0, 10.0]) if self.quick else np.linspace(2.0, 10.0, 9)
        quick = {"simulation.duration": 2.1} if self.quick else {}
        series = {m: [] for m in METHODS}
        losses = {m: [] for m in METHODS}
        for load in loads:
            for r in impctl.simulate(self.config("paper-2d-double-load-fast-approach.yaml"),
                                     set={**quick, "robot.end_mass": float(load)}):
                series[r.method].append(1e3 * r.metrics["rms_impedance_error"])
                losses[r.method].append(r.metrics["contact_losses"])
        self.data["trade_off_simulation"] = {"true_end_mass": loads.tolist(), "rms_mm": series, "losses": losses}
        fig, ax = plt.subplots(figsize=(7.5, 4.5))
        for m in METHODS:
            ax.plot(loads, series[m], "o-", color=COLORS[m], label=m)
            for x, y, n in zip(loads, series[m], losses[m]):
                if n:
                    ax.annotate(f"{n} lost", (x, y), textcoords="offset points", xytext=(4, 4), fontsize=7,
                                color=COLORS[m])
        ax.axvline(4.0, color="k", lw=0.8, ls=":")
        ax.set_xlabel("true end load [kg] (the controllers believe 4 kg)")
        ax.set_ylabel("RMS impedance error [mm]")
        ax.set_title("Impedance error against a model error (paper-2d-double-load-fast-approach.yaml)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        self.figure(fig, "trade-off-simulation",
                    "The same dilemma by simulation: the impedance error of each method as the true load departs "
                    "from the believed 4 kg; labels count contact losses.")

    # bad input ----------------------------------------------------------------------------
    FAULTS = [("nan_force", {}), ("force_spike", {}), ("stuck_force", {}), ("stale", {}), ("nan_velocity", {}),
              ("dropped_cycles", {"fault.duration": 0.005}), ("time_jump", {"fault.spike": [0.5, 0.0]})]

    # beyond the paper: the same task on a 7-joint arm in 6-D ----------------------------------
    def any_arm(self) -> None:
        self.progress("the Panda in 6-D (configs/panda-wall*.yaml)")
        self.heading("5. Beyond the paper: the task of Fig. 4 on the Panda, in 6-D")
        self.para("The Franka Emika Panda (models/panda.urdf through KDL, 7 joints) approaches a wall 3 cm in "
                  "front of its flange, presses 1 cm beyond it and slides 15 cm along it and back, its orientation "
                  "held by a rotational impedance on SO(3) (the rotation vector log(R<sub>0</sub> R<sup>T</sup>)); "
                  "the guard applies the URDF's torque limits and libfranka's 1000 N m/s torque rate. Variants: the "
                  "nominal one; a tool twice as heavy as every controller believes (Sec. 5.3's double load, on the "
                  "tool); a wall twice as stiff (Sec. 5.4). docs/robots.md gives the conventions.")
        variants = [("panda-wall.yaml", "nominal"), ("panda-wall-heavy-tool.yaml", "tool twice as heavy as believed"),
                    ("panda-wall-stiff.yaml", "wall twice as stiff")]
        model_file = os.path.join(self.src, "models", "panda.urdf")
        quick = {"simulation.duration": 2.2} if self.quick else {}
        fig, axes = plt.subplots(2, 3, figsize=(13, 6.5), sharex=True)
        rows = []
        self.data["panda"] = {}
        self.data["panda_unguarded"] = {}
        bare = {}
        for col, (name, label) in enumerate(variants):
            runs = {r.method: r for r in impctl.simulate(self.config(name), set={"robot.model": model_file, **quick})}
            bare[name] = {r.method: r for r in impctl.simulate(self.config(name), set={
                "robot.model": model_file, "guard.enabled": False, **quick})}
            self.data["scenario_yaml"][name] = impctl.scenario_yaml(self.config(name),
                                                                    set={"robot.model": model_file, **quick})
            self.data["panda"][name] = {m: r.metrics for m, r in runs.items()}
            self.data["panda_unguarded"][name] = {m: r.metrics for m, r in bare[name].items()}
            af, ar = axes[0][col], axes[1][col]
            ref = runs["DB-IC"]
            af.plot(ref.t, ref.force_model[:, 0], "--", color=COLORS["model"], lw=1.4, label="ideal model")
            for m in METHODS:
                r = runs[m]
                af.plot(r.t, r.force[:, 0], "-", color=COLORS[m], lw=1.0, label=m)
                ar.plot(r.t, 1e3 * _rotation_angle(r.x[:, 3:6], r.x0[:, 3:6]), "-", color=COLORS[m], lw=1.0, label=m)
            for guard, these in (("on", runs), ("off", bare[name])):
                for m in METHODS:
                    g = these[m].metrics
                    rows.append([label, guard, m, f"{1e3 * g['rms_impedance_error']:.3f}",
                                 f"{1e3 * g['peak_impedance_error']:.3f}", f"{1e3 * g['rms_orientation_error']:.3f}",
                                 f"{g['contact_losses']} ({g['model_contact_losses']})", f"{g['peak_force']:.1f}",
                                 f"{g['steady_force']:.1f} ({g['model_steady_force']:.1f})",
                                 f"{g['ik']['mean_iterations']:.2f}" if m != "DB-IC" else "-",
                                 g["guard"]["fault"], g["guard"]["rate_limited_cycles"]])
            af.set_title(label, fontsize=9)
            af.set_ylabel("force on the wall, along its normal [N]" if col == 0 else "")
            ar.set_ylabel("orientation from x₀'s [mrad]" if col == 0 else "")
            ar.set_xlabel("time [s]")
            for a in (af, ar):
                a.grid(alpha=0.3)
            if col == 0:
                af.legend(fontsize=7)
        fig.suptitle("The Panda pressing and sliding along a wall in 6-D (configs/panda-wall*.yaml)", fontsize=10)
        self.figure(fig, "panda-wall",
                    "Top: the contact force along the wall normal, each method against the ideal impedance; bottom: "
                    "the end effector's orientation from the held one, |log(R R₀ᵀ)|. Columns: nominal, a tool twice "
                    "as heavy as believed, a wall twice as stiff.")
        self.table(["variant", "guard", "method", "rms err [mm]", "peak err [mm]", "rms rot [mrad]",
                    "losses (model)", "peak F [N]", "steady F [N] (model)", "IK iterations / cycle", "guard fault",
                    "rate-limited cycles"], rows)
        nominal_on, nominal_off = self.data["panda"]["panda-wall.yaml"], self.data["panda_unguarded"]["panda-wall.yaml"]
        ratio = nominal_on["DB-IC"]["rms_impedance_error"] / nominal_off["DB-IC"]["rms_impedance_error"]
        rot_ratio = nominal_on["DB-IC"]["rms_orientation_error"] / nominal_off["DB-IC"]["rms_orientation_error"]
        self.para("err: |p − p<sub>model</sub>| against the ideal impedance; rot: |log(R R<sub>model</sub><sup>T</sup>)|; "
                  "losses: contact → free while x<sub>0</sub> holds its full depth (docs/simulation.md), the ideal "
                  "model's in brackets. Guard on is the scenario as shipped, with the Panda's real limits; off, the "
                  "method alone. The guard's 1000 N m/s torque-rate limit acts at each impact (the rate-limited "
                  "cycles): the impedance's torque step is spread over tens of milliseconds, the arm rebounds once "
                  f"per cycle, and DB-IC's error is {ratio:.0f} times the unguarded one in translation and "
                  f"{rot_ratio:.0f} times in orientation. "
                  "The heavier tool costs DB-IC, whose torque lacks the extra weight, a static error whose closed "
                  "form K<sup>−1</sup> M J H<sup>−1</sup> Δg the tests check (tests/test_robot_scenario.cpp); "
                  "PB-IC's inner loop takes most of it back, as the paper's Sec. 5.3 finds on the planar arm.")
        self.figure(contact_phase_figure(bare["panda-wall.yaml"]["DB-IC"], bare["panda-wall-heavy-tool.yaml"]["DB-IC"]),
                    "contact-phase",
                    "What the contact metrics count, on the first contact phase of the unguarded DB-IC runs. Losses, "
                    "time out of contact and the steady force are counted in the hold, where x₀ is at its full depth; "
                    "a departure on the ramp out is planned, not a loss (docs/simulation.md).")

    def guard(self) -> None:
        self.heading("4. Beyond the paper: the controllers under bad input")
        self.progress("the guard")
        scenario = self.config("guarded-nominal.yaml")
        duration = {"simulation.duration": 1.5 if self.quick else 2.0}
        rows, table = [], {}
        for kind, extra in self.FAULTS:
            runs = impctl.simulate(scenario, set={**duration, "fault.kind": kind, "fault.time": 1.0, **extra})
            table[kind] = {r.method: r.metrics["guard"] for r in runs}
            rows.append([kind] + [f"{r.metrics['guard']['fault']} at {r.metrics['guard']['fault_at']:.3f} s"
                                  for r in runs] + [max(r.metrics["guard"]["peak_torque"] for r in runs)])
        self.data["guard_faults"] = table
        self.para("Each measurement fault injected at t = 1 s into the nominal task, every controller behind "
                  "GuardedController (configs/guarded-nominal.yaml). The guard latches the fault in the cycle "
                  "that can see it and holds; the method behind it never sees the bad value "
                  "(tests/test_guard_in_the_loop.cpp, docs/reliability.md).")
        self.table(["injected fault"] + METHODS + ["peak |τ| [N m]"],
                   [r[:-1] + [f"{r[-1]:.1f}"] for r in rows])

        guarded = impctl.simulate(scenario, controller="pb", set={**duration, "fault.kind": "nan_force", "fault.time": 1.0})
        bare = impctl.simulate(scenario, controller="pb",
                               set={**duration, "fault.kind": "nan_force", "fault.time": 1.0, "guard.enabled": False})
        self.data["guard_nan_force_unguarded"] = bare.metrics
        fig, (af, at) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        window = (guarded.t > 0.9) & (guarded.t < 1.3)
        af.plot(guarded.t[window], guarded.force_measured[window, 0], color=COLORS["PB-IC"], label="F_x as measured")
        af.plot(guarded.t[window], guarded.force[window, 0], "k:", lw=1, label="F_x true")
        nan_at = guarded.t[np.isnan(guarded.force_measured[:, 0])]
        for t in nan_at:
            af.axvline(t, color=COLORS["DB-IC"], lw=1, ls="--", label="the NaN reading (a gap of one sample)")
        af.set_ylabel("F_x [N]")
        af.legend(fontsize=8)
        af.grid(alpha=0.3)
        at.plot(guarded.t[window], guarded.tau[window, 0], color=COLORS["PB-IC"], label="τ₁ guarded")
        bw = (bare.t > 0.9) & (bare.t < 1.3)
        at.plot(bare.t[bw], bare.tau[bw, 0], "--", color=COLORS["DB-IC"], label="τ₁ unguarded (the run stops: NaN torque)")
        held = guarded.holding & window
        at.fill_between(guarded.t, at.get_ylim()[0], at.get_ylim()[1], where=held, color="#ddd", label="holding")
        at.set_xlabel("t [s]")
        at.set_ylabel("τ₁ [N m]")
        at.legend(fontsize=8)
        at.grid(alpha=0.3)
        fig.suptitle("PB-IC, one NaN force reading at t = 1 s", fontsize=10)
        self.figure(fig, "guard-nan-force",
                    "A NaN force reading at t = 1 s. Guarded, PB-IC latches non_finite_force in that cycle and the "
                    "torque goes, within the torque-rate limit, to the damping hold; unguarded, the NaN reaches "
                    f"the torque and the run stops ({bare.metrics['status']} at {bare.metrics['diverged_at']:.3f} s).")


    # the robustness/accuracy map by simulation ------------------------------------------------
    def maps(self) -> None:
        self.heading("6. The robustness/accuracy map by simulation (impctl sweep)")
        self.para("What the paper argues for and never draws: every method over a grid of model error and wall "
                  "stiffness, each point a full contact run (impctl.sweep_scenarios, the engine of impctl sweep, "
                  "on every core). The controllers believe a 4 kg end load; the true load varies. Left: contact "
                  "losses (robustness); right: the RMS impedance error (accuracy).")
        n = 8 if self.quick else 50
        quick = {"simulation.duration": 2.1} if self.quick else {}
        self.progress(f"the planar map ({n} x {n} x 3 runs)")
        table = impctl.sweep_scenarios(
            self.config("paper-2d-nominal.yaml"),
            {"robot.end_mass": (2.0, 8.0, n), "wall.stiffness": (2e4, 2e5, n)},
            set={**quick, "controller_model.end_mass": 4.0})
        self._map_figure(table, "robot.end_mass", "true end load [kg] (believed: 4 kg)", "map-planar",
                         "The paper's planar task (paper-2d-nominal.yaml) over the true end load and the wall "
                         f"stiffness, {n} x {n} points per method. Contact losses count contact-to-free transitions "
                         "while x_0 holds its full depth in the wall; the error is |x - x_model| against the ideal "
                         "impedance.")
        m = 2 if self.quick else 6
        self.progress(f"the Panda map ({m} x {m} x 3 runs)")
        panda = impctl.sweep_scenarios(
            self.config("panda-wall.yaml"),
            {"tool.mass": (0.5, 2.0, m), "wall.stiffness": (1e4, 4e4, m)},
            set={**({"simulation.duration": 1.2} if self.quick else {}), "controller_tool.mass": 1.0})
        self._map_figure(panda, "tool.mass", "true tool mass [kg] (believed: 1 kg)", "map-panda",
                         f"The Panda wall task (panda-wall.yaml, 6-D) over the true tool mass and the wall stiffness, "
                         f"{m} x {m} points per method.")

    def _map_figure(self, table, load_key: str, load_label: str, name: str, caption: str) -> None:
        method = table.column("method")
        load, stiff = table.column(load_key), table.column("wall.stiffness")
        losses, rms = table.column("contact_losses"), table.column("rms_impedance_error")
        loads, stiffs = np.unique(load), np.unique(stiff)
        self.data[name] = {"csv": table.csv()}
        fig, axes = plt.subplots(2, 3, figsize=(13, 7.5), constrained_layout=True)
        extent = [stiffs[0] / 1e3, stiffs[-1] / 1e3, loads[0], loads[-1]]
        top = max(1.0, float(np.nanmax(losses)))
        finite = rms[np.isfinite(rms) & (rms > 0)]
        low, high = (1e3 * finite.min(), 1e3 * finite.max()) if finite.size else (1e-3, 1.0)
        for col, (key, label) in enumerate((("db", "DB-IC"), ("pb", "PB-IC"), ("im", "IM-IC"))):
            sel = method == key
            grid_l = np.full((len(loads), len(stiffs)), np.nan)
            grid_e = np.full((len(loads), len(stiffs)), np.nan)
            for a, b, l, e in zip(load[sel], stiff[sel], losses[sel], rms[sel]):
                i, j = np.searchsorted(loads, a), np.searchsorted(stiffs, b)
                grid_l[i, j], grid_e[i, j] = l, 1e3 * e
            im0 = axes[0, col].imshow(grid_l, origin="lower", aspect="auto", extent=extent, cmap="magma_r",
                                      vmin=0, vmax=top)
            im1 = axes[1, col].imshow(grid_e, origin="lower", aspect="auto", extent=extent, cmap="viridis",
                                      norm=matplotlib.colors.LogNorm(vmin=low, vmax=high))
            axes[0, col].set_title(f"{label}: contact losses")
            axes[1, col].set_title(f"{label}: RMS impedance error [mm]")
            for a in (axes[0, col], axes[1, col]):
                a.set_xlabel("wall stiffness K_e [kN/m]")
                a.set_ylabel(load_label)
        fig.colorbar(im0, ax=axes[0, :], shrink=0.8)
        fig.colorbar(im1, ax=axes[1, :], shrink=0.8)
        self.figure(fig, name, caption)

    # sampled data and robust tuning --------------------------------------------------------
    def sampled_and_tuning(self) -> None:
        self.progress("sampled data and robust tuning")
        self.heading("7. Beyond the paper: sampled data, and tuning for the trade-off (impctl tune)")
        self.para("The paper analyses the loops in continuous time; every robot runs its controller in sampled "
                  "data. Here each loop as the code runs it: the controller every T seconds, its torque held "
                  "(zero-order hold), the plant exact in between (docs/tuning.md). Eigenvalues z of the controller "
                  "block, shown as ln(z)/T; intervals exact (where a root crosses |z| = 1).")
        continuous = self.data["analyze"] if "analyze" in self.data else impctl.analyze()
        periods = (0.01, 0.001)
        sampled = {T: impctl.analyze_sampled(period=T) for T in periods}
        self.data["sampled"] = {str(T): sampled[T] for T in periods}

        def interval(iv):
            if not iv["nominal_stable"]:
                return "none"
            lo = ("(" if iv["lower_end"] != "search_range" else "[") + f"{iv['lower']:.4f}"
            hi = f"{iv['upper']:.4f}" + (")" if iv["upper_end"] != "search_range" else "]")
            return f"{lo}, {hi}"

        def nearest_pair(cs, ref):
            best, pair = float("inf"), ("-", "-")
            for i, a in enumerate(cs):
                for j, b in enumerate(cs):
                    if i != j:
                        d = max(abs(complex(*ref[0]) - complex(*a)), abs(complex(*ref[1]) - complex(*b)))
                        if d < best:
                            best, pair = d, (a, b)
            return pair

        rows = []
        for m in continuous["methods"]:
            ref = m["controller"]["eigenvalues"]
            row = [m["method"], "continuous", f"{ref[0][0]:.2f} ± {abs(ref[0][1]):.2f}i", "yes" if m["stable"] else "NO"]
            rows.append(row + [interval(m["robustness"][a]) for a in ("eps_M", "eps_B", "eps_K")])
            for T in periods:
                s = sampled[T]["methods"][m["method"]]
                a, _ = nearest_pair(s["controller_s"], ref)
                rows.append([m["method"], f"T = {T * 1e3:g} ms", f"{a[0]:.2f} ± {abs(a[1]):.2f}i",
                             "yes" if s["stable"] else "NO"] + [interval(s["robustness"][x]) for x in ("eps_M", "eps_B", "eps_K")])
        self.table(["method", "time", "controller pair [1/s]", "stable", "eps_M", "eps_B", "eps_K"], rows)

        # the paper's 1-D conclusions, recomputed under sampling. Robustness to eps_B: the distance
        # from the nominal error (0) to the nearer end of its stable interval; accuracy: the distance
        # of the controller pair from the impedance's pair
        def margin(iv):
            return min(iv["upper"], -iv["lower"]) if iv["nominal_stable"] else -1.0

        def distance(pair_s, model):
            a, b = nearest_pair(pair_s, model)
            if a == "-":
                return float("inf")
            return max(abs(complex(*model[0]) - complex(*a)), abs(complex(*model[1]) - complex(*b)))

        model = continuous["model"]["eigenvalues"]
        cont = {m["method"]: m for m in continuous["methods"]}
        c_margin = {k: margin(m["robustness"]["eps_B"]) for k, m in cont.items()}
        c_accuracy = {k: m["accuracy"]["eigen_distance"] for k, m in cont.items()}
        order_r = sorted(c_margin, key=lambda k: -c_margin[k])
        order_a = sorted(c_accuracy, key=lambda k: c_accuracy[k])
        claims = []
        for T in periods:
            sm = sampled[T]["methods"]
            s_margin = {k: margin(sm[k]["robustness"]["eps_B"]) for k in sm}
            s_accuracy = {k: distance(sm[k]["controller_s"], model) for k in sm}
            s_order_r = sorted(s_margin, key=lambda k: -s_margin[k])
            s_order_a = sorted(s_accuracy, key=lambda k: s_accuracy[k])
            label = f"{T * 1e3:g} ms"
            claims.append([label, "robustness to eps_B, most to least: " + " > ".join(order_r),
                           "holds" if s_order_r == order_r else "fails: " + " > ".join(s_order_r),
                           ", ".join(f"{k} {s_margin[k]:.4f}" for k in s_order_r)])
            claims.append([label, "accuracy, best to worst: " + " > ".join(order_a),
                           "holds" if s_order_a == order_a else "fails: " + " > ".join(s_order_a),
                           ", ".join(f"{k} {s_accuracy[k]:.3f} 1/s" for k in s_order_a)])
            claims.append([label, "every method stable at the nominal plant",
                           "holds" if all(sm[k]["stable"] for k in sm) else "fails",
                           ", ".join(f"{k} |z| {sm[k]['controller_radius']:.4f}" for k in sm)])
        self.data["sampled_claims"] = claims
        self.heading("Which of the 1-D conclusions survive sampling", 3)
        self.table(["period", "conclusion (continuous)", "in sampled data", "the figures"], claims)
        self.para("Robustness: the distance from the nominal error to the nearer end of eps_B's stable interval; "
                  "accuracy: the distance of the controller's pair (sampled: the two s-plane equivalents nearest) "
                  "from the desired impedance's pair. Computed in this run.")

        # the Pareto front
        self.heading("The Pareto front: the best accuracy each method can reach as the uncertainty grows", 3)
        box = {"eps_M": (-0.3, 0.3), "eps_B": (-0.1, 0.2), "eps_K": (-0.5, 0.5)}
        # the quick configuration (the tests): a coarser grid and three boxes
        factors = [0.5, 1.0, 2.0] if self.quick else [round(0.2 * k, 10) for k in range(1, 11)]
        grid = 17 if self.quick else 51
        fronts = {"continuous": impctl.tune(box, pareto=factors, grid=grid),
                  "sampled, T = 10 ms": impctl.tune(box, sampled=True, period=0.01, pareto=factors, grid=grid),
                  "sampled, T = 1 ms": impctl.tune(box, sampled=True, period=0.001, pareto=factors, grid=grid)}
        self.data["tune"] = fronts
        fig, ax = plt.subplots(figsize=(7.5, 4.5))
        for style, (label, doc) in zip(("-", "--", ":"), fronts.items()):
            for k, method in enumerate(METHODS):
                xs = [p["factor"] for p in doc["pareto"] if p["designs"][k]["found"]]
                ys = [p["designs"][k]["accuracy"] for p in doc["pareto"] if p["designs"][k]["found"]]
                if xs:
                    ax.plot(xs, ys, style, marker="o" if method == "DB-IC" else None, color=COLORS[method],
                            label=f"{method}, {label}")
        ax.set_xlabel("box size (x the box eps_M ±0.3, eps_B -0.1..0.2, eps_K ±0.5, about its centre)")
        ax.set_ylabel("|λ0 − λm| at the nominal plant [1/s]")
        ax.set_yscale("symlog", linthresh=1.0)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        self.figure(fig, "pareto-front", "The best accuracy (distance of the controller pair from the desired "
                    "impedance's) of a design proven stable over the whole box, against the box's size: continuous "
                    "(solid), sampled at 10 ms (dashed) and at 1 ms (dotted). DB-IC has no free parameter: a point where it is stable "
                    "on the box. impctl tune --pareto; proofs in docs/tuning.md")
        rows = []
        for label, doc in fronts.items():
            for d in doc["designs"]:
                rows.append([label, d["method"], "yes" if d["found"] else "no",
                             f"{d['p_gain']:.4g}" if "p_gain" in d else "-", f"{d['d_gain']:.4g}" if "d_gain" in d else "-",
                             f"{d['integration_step']:.4g}" if "integration_step" in d else "-",
                             "-" if d["accuracy"] is None else f"{d['accuracy']:.4g}", f"{d['box_factor']:.3f}"])
        self.para("The designs for the box itself (factor 1):")
        self.table(["stability", "method", "robust", "P [1/s²]", "D [1/s]", "Δt [s]", "accuracy [1/s]", "box factor"], rows)

    # ---------------------------------------------------------------------------------------
    def write(self) -> str:
        os.makedirs(self.out, exist_ok=True)
        self.one_d()
        self.two_d()
        self.trade_off()
        self.guard()
        self.any_arm()
        self.maps()
        self.sampled_and_tuning()
        seconds = time.monotonic() - self.started
        self.data["impctl"] = {"version": impctl.__version__, "commit": impctl.git_commit}
        self.data["seconds"] = seconds
        self.data["quick"] = self.quick
        self.data["figures"] = self.figures
        params = "".join(f"<details><summary>{html.escape(s)}</summary><pre>{html.escape(y)}</pre></details>"
                         for s, y in self.data["scenario_yaml"].items())
        stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
        page = f"""<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>impctl: reproduction of Valency &amp; Zacksenhouse (2003)</title>
<style>
body {{ font-family: sans-serif; max-width: 1150px; margin: 2em auto; padding: 0 1em; color: #222; }}
table {{ border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.85em; }}
th, td {{ border: 1px solid #ccc; padding: 3px 7px; text-align: left; vertical-align: top; }}
th {{ background: #f0f0f0; }}
figure {{ margin: 1em 0 2em; }} img {{ max-width: 100%; }} figcaption {{ font-size: 0.85em; color: #444; }}
pre {{ font-size: 0.75em; background: #f8f8f8; padding: 0.5em; }}
</style></head><body>
<h1>impctl: reproduction of "Accuracy/Robustness Dilemma in Impedance Control"</h1>
<p>Valency &amp; Zacksenhouse, ASME J. Dyn. Sys. Meas. Control, 2003. impctl {html.escape(impctl.__version__)}
(commit {html.escape(impctl.git_commit)}), written {stamp} in {seconds:.1f} s{' (quick configuration)' if self.quick else ''}.
Every number on this page comes from this run.</p>
{''.join(self.sections)}
<h2>8. Parameters of each scenario</h2>
{params}
<p>The 1-D example is configs/paper-1d.yaml (the built-in default). The notation and signs are in docs/notation.md.</p>
</body></html>
"""
        index = os.path.join(self.out, "index.html")
        _write_whole(index, lambda f: f.write(page))
        _write_whole(os.path.join(self.out, "report.json"), lambda f: json.dump(self.data, f, indent=1, default=_jsonable))
        return index


def _write_whole(path: str, write, binary: bool = False) -> None:
    """Writes a file whole or not at all: into PATH.part-PID beside it, flushed and synced, then
    renamed over PATH; on any failure the temporary file is removed and the OSError raised."""
    tmp = f"{path}.part-{os.getpid()}"
    try:
        with open(tmp, "wb" if binary else "w", **({} if binary else {"encoding": "utf-8"})) as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def _rotation_angle(phi_a: np.ndarray, phi_b: np.ndarray) -> np.ndarray:
    """|log(exp(a) exp(b)^T)| row by row, for plotting (the library's own metrics use so3.hpp)."""
    def exp(phi):
        theta = np.linalg.norm(phi)
        if theta == 0.0:
            return np.eye(3)
        k = phi / theta
        kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        return np.eye(3) + np.sin(theta) * kx + (1 - np.cos(theta)) * kx @ kx
    out = np.empty(len(phi_a))
    for i, (a, b) in enumerate(zip(phi_a, phi_b)):
        c = (np.trace(exp(a) @ exp(b).T) - 1.0) / 2.0
        out[i] = np.arccos(np.clip(c, -1.0, 1.0))
    return out


def _robust_accuracy(method_doc: dict) -> tuple:
    return (method_doc["accuracy"]["eigen_distance"], method_doc["robustness"]["eps_B"]["upper"],
            method_doc["robustness"]["eps_K"]["upper"])


def _jsonable(o):
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    raise TypeError(type(o))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m impctl.report", description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/report", help="output folder (default out/report)")
    parser.add_argument("--quick", action="store_true", help="a shortened configuration (fewer points, shorter runs)")
    parser.add_argument("--claims", default=None, help="the claims matrix to show (python3 -m impctl.claims's "
                                                       "matrix.json; default: the committed docs/claims-matrix.json)")
    args = parser.parse_args(argv)
    try:
        index = Report(args.out, args.quick, args.claims).write()
    except OSError as e:  # a full disk, a folder that cannot be written: named, exit 3 as the CLI's
        print(f"impctl report: error: {e.filename or args.out}: could not be written: {e.strerror}", file=sys.stderr)
        return 3
    print(f"impctl report: {index}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
