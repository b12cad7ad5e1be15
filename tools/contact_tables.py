#!/usr/bin/env python3
"""The contact runs' tables quoted in the docs, from `impctl simulate --json`.

  tools/contact_tables.py IMPCTL panda    docs/robots.md: the Panda's three variants, guarded (as
                                          shipped) and unguarded (the method alone), on the built-in
                                          plant
  tools/contact_tables.py IMPCTL plants   docs/plants.md: the built-in plant beside MuJoCo on the
                                          paper's task and the Panda's
  tools/contact_tables.py IMPCTL arms     docs/robots.md: each shipped arm's wall task (the Panda's
                                          config, and the UR5e's and the iiwa's that impctl init
                                          writes), guarded, on both plants

Run from the repository root (tools/panda-table.sh and tools/plant-table.sh do, for
tools/doc-outputs.sh). The runs go two at a time (this machine's two cores); the output does not
depend on their order.
"""
import json
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


def simulate(impctl, config, sets=(), plant="builtin", controller="all"):
    args = [impctl, "simulate", f"configs/{config}", "--json", "--plant", plant, "--controller", controller]
    for s in sets:
        args += ["--set", s]
    out = subprocess.run(args, check=True, capture_output=True, text=True, stdin=subprocess.DEVNULL).stdout
    return {r["method"]: r["metrics"] for r in json.loads(out)["runs"]}


def run_all(jobs):
    """jobs: {key: (impctl, config, sets, plant, controller)} -> {key: metrics by method}"""
    with ThreadPoolExecutor(max_workers=2) as pool:
        futures = {k: pool.submit(simulate, *args) for k, args in jobs.items()}
        return {k: f.result() for k, f in futures.items()}


def print_table(header, rows):
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)]
    for line in [header, ["-" * w for w in widths]] + rows:
        print("  ".join(str(x).ljust(w) for x, w in zip(line, widths)).rstrip())


VARIANTS = [("panda-wall.yaml", "nominal"), ("panda-wall-heavy-tool.yaml", "heavy tool"),
            ("panda-wall-stiff.yaml", "stiff wall")]
METHODS = ["DB-IC", "PB-IC", "IM-IC"]


def panda(impctl):
    jobs = {(config, guard): (impctl, config, [f"guard.enabled={guard}"], "builtin", "all")
            for config, _ in VARIANTS for guard in ("true", "false")}
    results = run_all(jobs)
    rows = []
    for config, label in VARIANTS:
        for guard in ("true", "false"):
            for m in METHODS:
                g = results[(config, guard)][m]
                rows.append([label, "on" if guard == "true" else "off", m,
                             f"{1e3 * g['rms_impedance_error']:.3f}", f"{1e3 * g['peak_impedance_error']:.3f}",
                             f"{1e3 * g['rms_orientation_error']:.2f}",
                             f"{g['contact_losses']} ({g['model_contact_losses']})",
                             f"{1e3 * g['time_out_of_contact']:.0f}",
                             f"{g['steady_force']:.2f} ({g['model_steady_force']:.2f})",
                             g["guard"]["rate_limited_cycles"], g["status"]])
    print_table(["variant", "guard", "method", "rms err [mm]", "peak err [mm]", "rms rot [mrad]",
                 "losses (model)", "out [ms]", "steady F [N] (model)", "rate-limited", "status"], rows)


def plants(impctl):
    cases = [  # label, config, sets, controller
        ("paper-2d-nominal", "paper-2d-nominal.yaml", [], "all"),
        ("panda-wall, guard on", "panda-wall.yaml", [], "all"),
        ("panda-wall, guard off", "panda-wall.yaml", ["guard.enabled=false"], "all"),
        ("paper-2d-nominal, mu 0.3", "paper-2d-nominal.yaml", ["wall.friction=0.3"], "all"),
        ("panda-wall, mu 0.3, guard on", "panda-wall.yaml", ["wall.friction=0.3"], "db"),
        ("panda-wall, mu 0.3, guard off", "panda-wall.yaml", ["wall.friction=0.3", "guard.enabled=false"], "db"),
    ]
    jobs = {(label, plant): (impctl, config, sets, plant, controller)
            for label, config, sets, controller in cases for plant in ("builtin", "mujoco")}
    results = run_all(jobs)
    rows = []
    for label, _, _, _ in cases:
        b, j = results[(label, "builtin")], results[(label, "mujoco")]
        for m in METHODS:
            if m not in b:
                continue
            rows.append([label, m, f"{1e3 * b[m]['rms_impedance_error']:.3f} / {1e3 * j[m]['rms_impedance_error']:.3f}",
                         f"{b[m]['peak_force']:.1f} / {j[m]['peak_force']:.1f}",
                         f"{b[m]['steady_force']:.2f} / {j[m]['steady_force']:.2f}",
                         f"{b[m]['contact_losses']} / {j[m]['contact_losses']}"])
    print_table(["scenario", "method", "rms err [mm] built-in / MuJoCo", "peak F [N]", "steady F [N]", "losses"], rows)


ARMS = [("panda-wall.yaml", "Panda"), ("ur5e-wall.yaml", "UR5e"), ("iiwa14-wall.yaml", "iiwa 14")]


def arms(impctl):
    jobs = {(config, plant): (impctl, config, [], plant, "all") for config, _ in ARMS for plant in ("builtin", "mujoco")}
    results = run_all(jobs)
    rows = []
    for config, label in ARMS:
        for m in METHODS:
            b, j = results[(config, "builtin")][m], results[(config, "mujoco")][m]
            rows.append([label, m, f"{1e3 * b['rms_impedance_error']:.3f} / {1e3 * j['rms_impedance_error']:.3f}",
                         f"{1e3 * b['rms_orientation_error']:.2f} / {1e3 * j['rms_orientation_error']:.2f}",
                         f"{b['peak_force']:.1f} / {j['peak_force']:.1f}",
                         f"{b['steady_force']:.2f} / {j['steady_force']:.2f} ({b['model_steady_force']:.2f})",
                         f"{b['contact_losses']} / {j['contact_losses']}", f"{b['status']} / {j['status']}"])
    print_table(["arm", "method", "rms err [mm] built-in / MuJoCo", "rms rot [mrad]", "peak F [N]",
                 "steady F [N] (model)", "losses", "status"], rows)


def main(argv):
    if len(argv) != 3 or argv[2] not in ("panda", "plants", "arms"):
        print("usage: tools/contact_tables.py IMPCTL panda|plants|arms", file=sys.stderr)
        return 2
    {"panda": panda, "plants": plants, "arms": arms}[argv[2]](argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
