#!/usr/bin/env python3
"""docs/images/contact-phase.png: one contact phase of configs/panda-wall.yaml and its heavy-tool
variant (DB-IC, unguarded), with the inside phase, the hold and the steady force's window that
the metrics use (docs/simulation.md). The report (make reproduce) draws the same figure.

    PYTHONPATH=build/release/python /usr/bin/python3 tools/contact-phase-figure.py [OUT.png]
"""
import os
import sys

import impctl
from impctl.report import _write_whole, contact_phase_figure

src = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(src, "docs", "images", "contact-phase.png")
model = {"robot.model": os.path.join(src, "models", "panda.urdf"), "robot.mjcf": os.path.join(src, "models", "panda.xml"),
         "guard.enabled": False}
runs = [impctl.simulate(os.path.join(src, "configs", name), controller="db", set=model)
        for name in ("panda-wall.yaml", "panda-wall-heavy-tool.yaml")]
fig = contact_phase_figure(runs[0], runs[1])
_write_whole(out, lambda f: fig.savefig(f, format="png", dpi=110, bbox_inches="tight"), binary=True)
print(out)
