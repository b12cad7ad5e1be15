"""One run of the planar contact task and its plot, in Python (the twin of simulate_contact.cpp).

    PYTHONPATH=build/release/python python3 examples/simulate_contact.py [plot.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import impctl

r = impctl.simulate("configs/paper-2d-nominal.yaml", controller="im",
                    set={"robot.end_mass": 8.0, "controller_model.end_mass": 4.0})
m = r.metrics
print(f"IM-IC, double load: rms impedance error {1e3 * m['rms_impedance_error']:.3f} mm, contact losses "
      f"{m['contact_losses']}, steady force {m['steady_force']:.1f} N (model {m['model_steady_force']:.1f} N)")

fig, (ax, af) = plt.subplots(1, 2, figsize=(10, 4))
ax.axvline(0.5, color="k", lw=1, label="wall")
ax.plot(r.x_model[:, 0], r.x_model[:, 1], "--", label="ideal model")
ax.plot(r.x[:, 0], r.x[:, 1], label="IM-IC")
ax.set_xlabel("x [m]"), ax.set_ylabel("y [m]"), ax.legend()
af.plot(r.t, r.force_model[:, 0], "--", label="ideal model")
af.plot(r.t, r.force[:, 0], label="IM-IC")
af.set_xlabel("time [s]"), af.set_ylabel("contact force [N]"), af.legend()
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "simulate_contact.png", dpi=100, bbox_inches="tight")
