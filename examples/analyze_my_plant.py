"""The 1-D accuracy/robustness analysis of your own plant, in Python (the twin of analyze_my_plant.cpp).

    PYTHONPATH=build/release/python python3 examples/analyze_my_plant.py
"""
import impctl

settling_time, zeta = 0.1, 0.7  # Eq. 13's rule for PB-IC's gains
omega = 4.6 / (zeta * settling_time)
report = impctl.analyze(set={
    "plant.mass": 2.0, "plant.damping": 200.0, "plant.stiffness": 0.0,
    "impedance.mass": 10.0, "impedance.damping": 100.0, "impedance.stiffness": 1000.0,
    "pb.p_gain": omega ** 2, "pb.d_gain": 2 * zeta * omega,
    "im.p_gain": 13.0, "im.d_gain": 87.0, "im.integration_step": 0.001,
})
lam = report["model"]["eigenvalues"][0]
print(f"desired impedance: {lam[0]:.3f} +- {lam[1]:.3f}i")
for m in report["methods"]:
    pair = m["controller"]["eigenvalues"][0]
    print(f"{m['method']}: pair {pair[0]:.3f} +- {pair[1]:.3f}i, stable for eps_B < {m['robustness']['eps_B']['upper']:.4f},"
          f" |dlambda| = {m['accuracy']['eigen_distance']:.3f} 1/s")
