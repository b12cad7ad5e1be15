"""A control loop written in Python over impctl's building blocks: a scenario's plant (MuJoCo's or
the built-in one, stepped by its split step), its force sensor, one controller with its guard, and
the ideal impedance the run is measured against. It runs the loop `impctl simulate` runs, in the
same order, and prints the same metrics for the same scenario (tests/python/test_blocks.py checks
that they are equal).

    python3 examples/python_loop.py configs/panda-wall.yaml --controller im --plant mujoco
    python3 examples/python_loop.py configs/paper-2d-nominal.yaml --controller pb --set guard.enabled=true

What the loop does each control period dt, as a robot's driver and controller would:
    sense      the plant's first half-step: q, qdot, the end effector's pose and the contact wrench
    measure    the force sensor's reading of F_int on the task's axes (noise, low-pass, delay)
    update     the controller: the torque (and PB-IC's, IM-IC's joint reference), the guard's verdict
    apply      the torque, `simulation.computation_delay` samples late, held over dt (zero-order hold)
    advance    the plant and the ideal impedance by dt / plant_step steps
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import sys

import numpy as np

import impctl


def run(scenario: str, method: str = "im", plant: str = "mujoco", set=None, guarded=None) -> dict:
    """One closed-loop run of `method` on `scenario`: its metrics, as ``impctl simulate --json``."""
    parts = impctl.load_scenario(scenario, set=set)
    if parts.not_in_blocks:  # a fault injection or a wrist sensor: impctl simulate models them, this loop does not
        raise impctl.ConfigError(f"impctl: error: {parts.not_in_blocks[0]} = (set): this loop does not model it "
                                 f"(impctl simulate does); a scenario without it")
    arm = parts.plant(plant)
    controller = parts.controller(method, guarded=guarded)
    sensor = parts.force_sensor()
    ideal = parts.ideal()
    axes = parts.task_axes
    dt, steps = parts.control_period, round(parts.control_period / parts.plant_step)

    arm.reset(parts.q_start)
    state = arm.sense()
    ideal.start(state.X_WE)  # the ideal impedance, at rest where the end effector starts
    metrics = ideal.metrics()
    # the torque queue of the computation delay; it starts holding the arm's weight (a bumpless start)
    pending = collections.deque([state.bias] * (parts.computation_delay + 1))
    controller.reset(state.q, state.qdot, sensor.measure(axes.select(state.contact_W)), 0.0, tau_measured=pending[0])

    diverged, diverged_at, status = False, 0.0, "ok"
    for k in range(parts.samples):
        t = k * dt
        if k > 0:
            state = arm.sense()
        force = axes.select(state.contact_W)  # F_int on the task's axes, as the wall feels it
        out = controller.update(state.q, state.qdot, sensor.measure(force), t, tau_measured=pending[0])
        pending.append(out.tau)
        pending.popleft()
        tau = pending[0]
        finite = bool(np.isfinite(state.q).all() and np.isfinite(state.qdot).all() and np.isfinite(tau).all())
        speed = float(np.linalg.norm(axes.select(state.V_WE)))
        if not finite or not speed < parts.divergence_speed:
            diverged, diverged_at = True, t
            status = ("diverged: end-effector speed above simulation.divergence_speed" if finite
                      else "diverged: non-finite state or torque")
        if finite:
            metrics.add(t, axes.coordinates(state.X_WE), ideal.x, force, ideal.force(t), tau,
                        state.in_contact, ideal.in_contact, ideal.x0_inside(t), out)
        if diverged:
            break
        arm.advance(tau, steps=steps)
        ideal.advance(t, steps=steps)
    return metrics.finish(diverged, diverged_at, status)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario", help="a scenario YAML (configs/panda-wall.yaml, configs/paper-2d-nominal.yaml)")
    p.add_argument("--controller", default="im", help="db, pb or im (default: im)")
    p.add_argument("--plant", default="mujoco", help="mujoco (default) or builtin")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="as impctl simulate --set")
    p.add_argument("--json", action="store_true", help="print the metrics as JSON")
    a = p.parse_args(argv)
    try:
        m = run(a.scenario, a.controller, a.plant, a.set)
    except impctl.ConfigError as e:
        print(e, file=sys.stderr)
        return 2
    if a.json:
        print(json.dumps(m, indent=2, sort_keys=True))
        return 0
    name = {"db": "DB-IC", "pb": "PB-IC", "im": "IM-IC"}[a.controller]
    rot = m["rms_orientation_error"] * 1e3
    print("method  rms err [mm]  peak err [mm]  rms rot [mrad] losses  peak F [N] steady F [N] status")
    print(f"model   {'-':<13} {'-':<14} {'-':<14} {m['model_contact_losses']:<7} {m['model_peak_force']:<10.1f} "
          f"{m['model_steady_force']:<11.1f} the ideal impedance against the wall")
    print(f"{name:<7} {m['rms_impedance_error'] * 1e3:<13.3f} {m['peak_impedance_error'] * 1e3:<14.3f} "
          f"{rot if not math.isnan(rot) else 0.0:<14.3f} {m['contact_losses']:<7} {m['peak_force']:<10.1f} "
          f"{m['steady_force']:<11.1f} {m['status']}")
    g = m["guard"]
    print(f"  guard: fault {g['fault']}, {g['held_cycles']} cycles held, {g['rate_limited_cycles']} cycles "
          f"torque-rate limited, {g['torque_limited_cycles']} torque limited")
    return 0


if __name__ == "__main__":
    sys.exit(main())
