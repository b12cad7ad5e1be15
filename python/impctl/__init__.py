"""impctl: impedance control of robot manipulators, after Valency & Zacksenhouse (2003).

The Python face of the C++ library. It gives the same numbers as the ``impctl`` command line
(the same code computes both), with time series as numpy arrays.

    import impctl
    report = impctl.analyze()                                  # the paper's 1-D example
    report["methods"][2]["controller"]["eigenvalues"]          # IM-IC's pair
    sweep = impctl.sweep("eps_B", -0.8, 0.8, 161)              # the data of Fig. 2
    r = impctl.simulate("configs/paper-2d-nominal.yaml", controller="im")
    r.t, r.x, r.force, r.metrics

and the building blocks a loop of one's own is made of (examples/python_loop.py):

    arm = impctl.RobotModel("models/panda.urdf", tip="panda_link8")
    arm.compute(q, qdot)["H"]                                  # the terms at (q, qdot)
    parts = impctl.load_scenario("configs/panda-wall.yaml")
    controller = parts.controller("im")                        # guarded as the scenario says
    plant = parts.plant("mujoco")                              # reset, sense, advance
    out = controller.update(q, qdot, f_int, t)                 # out.tau, out.q_d, out.guard

Bad input raises :class:`ConfigError`, whose message holds the lines the command line prints,
each naming the field, its value and the constraint.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Dict, List, Mapping, Optional, Sequence, Union

import numpy as np

from . import _impctl

__version__ = _impctl.__version__
git_commit = _impctl.git_commit

Overrides = Union[None, Mapping[str, object], Sequence[str]]


# Bad input, from the whole runs and the building blocks alike: the C++ module's exception (a
# ValueError), with its lines as ``errors``.
ConfigError = _impctl.ConfigError
#: True when a run's status says it went to its end: "ok", "fault: ..." or "far from the model:
#: ..." (its metrics are whole); False when it was stopped, diverged or never ran
ran_to_the_end = _impctl.ran_to_the_end
ConfigError.__module__ = "impctl"
ConfigError.__doc__ = """Bad input. ``str(e)`` is what the command line prints; ``e.errors`` lists its lines,
each ``FIELD = VALUE: CONSTRAINT``."""
ConfigError.errors = property(lambda self: [line.removeprefix("impctl: error: ") for line in str(self).splitlines()])


def _sets(overrides: Overrides) -> List[str]:
    """``{"impedance.damping": 400}`` or ``["impedance.damping=400"]`` to KEY=VALUE strings."""
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        out = []
        for key, value in overrides.items():
            if isinstance(value, (list, tuple, np.ndarray)):
                value = "[" + ", ".join(_yaml_value(v) for v in value) + "]"
            else:
                value = _yaml_value(value)
            out.append(f"{key}={value}")
        return out
    return [str(s) for s in overrides]


def _yaml_value(v: object) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_yaml_value(x) for x in v) + "]"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def _call(fn, *args):
    return fn(*args)


def analyze(config: Optional[str] = None, set: Overrides = None) -> dict:
    """The 1-D accuracy/robustness analysis (Sec. 3, 4.3): the document of ``impctl analyze --json``.

    Args:
        config: a YAML file in the layout of ``configs/paper-1d.yaml``; ``None``: the paper's
            example (Sec. 3.5).
        set: overrides, ``{"impedance.damping": 400, "robustness.range": [-2, 2]}``.

    Returns:
        A dict of schema ``impctl.analyze/1`` (docs/analysis-1d.md). For each method, it holds
        the eigenvalues, the controller pair, the stable intervals of eps_M, eps_B and eps_K, the
        accuracy figures, and the composed A and B.
    """
    return json.loads(_call(_impctl.analyze_json, config or "", _sets(set)))


def analyze_sampled(config: Optional[str] = None, set: Overrides = None, period: float = 0.01,
                    delay: int = 0) -> dict:
    """The 1-D loops in sampled data (the controller every ``period`` seconds, its torque held and
    applied ``delay`` samples late): the ``sampled`` block of ``impctl analyze --sampled --json``.

    Returns:
        A dict: ``period``, ``delay``, and per method (``methods["DB-IC"]`` ...) the controller
        block's eigenvalues ``controller_z`` and their s-plane equivalents ``controller_s`` (pairs
        [re, im]), ``controller_radius``, ``stable``, and the exact stable intervals of each error
        alone (``robustness``) with their scan-and-bisection check (``robustness_check``).
    """
    return json.loads(_call(_impctl.analyze_sampled_json, config or "", _sets(set), float(period), int(delay)))


def tune(uncertainty: dict, config: Optional[str] = None, set: Overrides = None, method: str = "all",
         sampled: bool = False, period: float = 0.01, delay: int = 0, accuracy: str = "eigen",
         min_damping: float = 0.0, max_radius: float = 1.0, grid: int = 51, pareto=None, ranges: Optional[dict] = None,
         robot: Optional[str] = None, tip: str = "", site: str = "", at=None, along: Optional[str] = None,
         axis: str = "x", spread: float = 0.3, samples: int = 200, scenario: Optional[str] = None,
         validate: int = 5, jobs: int = 0, contact_tolerance: float = 0.01) -> dict:
    """The most accurate design of each method proven stable over a box of model errors: the
    document of ``impctl tune --json`` (schema ``impctl.tune/1``, docs/tuning.md), in the same
    three forms and through the same library functions.

    Args:
        uncertainty: the box, ``{"eps_M": (-0.3, 0.3), "eps_B": (0, 0.2)}``; an axis left out is
            held at the config's error. With ``scenario``, eps_M only (required).
        config, set: the 1-D config and its overrides; with ``scenario``, ``set`` overrides the
            scenario's keys instead.
        method: ``"db"``, ``"pb"``, ``"im"`` or ``"all"``.
        sampled, period, delay: stability and accuracy in sampled data (not with ``scenario``,
            whose own control period and delay are used).
        accuracy: ``"eigen"``, ``"force_step"``, ``"x0_step"`` or ``"offset"``.
        min_damping: continuous margin; max_radius: sampled margin.
        pareto: factors by which to scale the box for the Pareto front (e.g. ``[0.5, 1, 1.5, 2]``).
        ranges: the search's ranges, ``{"P": (1, 1e5), "D": (0.1, 1e3), "dt": (1e-4, 0.05)}``.
        robot, tip, site, at, spread, samples: a real arm (``impctl tune --robot``): per ``axis``
            (``"x,z"``), its apparent mass over the region around ``at`` is the plant's mass.
        along: a scenario file whose nominal run gives the arm's configurations instead (``--along``).
        scenario, validate, jobs, contact_tolerance: a contact scenario's own 1-D problem along
            its wall's normal, validated by sweeping it (``impctl tune --scenario``).
    """
    methods = ["db", "pb", "im"] if method == "all" else [method]
    ranges = {str(k): (float(lo), float(hi)) for k, (lo, hi) in (ranges or {}).items()}
    if scenario is not None:
        given = {"config": config is not None, "robot": robot is not None, "along": along is not None,
                 "sampled": bool(sampled), "pareto": bool(pareto)}
        clash = [name for name, on in given.items() if on]
        if clash:
            raise ConfigError(f"impctl: error: {clash[0]} = given: conflicts with scenario, whose arm, period and "
                              "problem are the scenario's")
        unknown = sorted(k for k in uncertainty if k != "eps_M")
        if unknown:
            raise ConfigError(f"impctl: error: uncertainty = {unknown[0]!r}: must be eps_M with scenario "
                              "(controller_model.inertia_scale - 1)")
        eps_m = [float(v) for v in uncertainty["eps_M"]] if "eps_M" in uncertainty else []
        return json.loads(_call(_impctl.tune_scenario_json, scenario, _sets(set), eps_m, methods, accuracy,
                                float(max_radius), int(grid), ranges, int(validate), int(jobs),
                                float(contact_tolerance)))
    nan = float("nan")
    box = []
    unknown = sorted(set_ for set_ in uncertainty if set_ not in ("eps_M", "eps_B", "eps_K"))
    if unknown:
        raise ConfigError(f"impctl: error: uncertainty = {unknown[0]!r}: must be eps_M, eps_B or eps_K")
    for name in ("eps_M", "eps_B", "eps_K"):
        lo, hi = uncertainty.get(name, (nan, nan))
        box += [float(lo), float(hi)]
    arm = _impctl.ArmArgs()
    arm.robot = robot or ""
    arm.tip, arm.site = tip, site
    arm.at = [float(v) for v in (at if at is not None else [])]
    arm.along = along or ""
    arm.axes = [a.strip() for a in axis.split(",")]
    arm.spread, arm.samples = float(spread), int(samples)
    return json.loads(_call(_impctl.tune_json, config or "", _sets(set), box, methods, bool(sampled), float(period),
                            int(delay), accuracy, float(min_damping), float(max_radius), int(grid),
                            [float(f) for f in (pareto or [])], ranges, arm))


def paper() -> dict:
    """The paper's printed 1-D numbers beside impctl's: the document of ``impctl paper --json``."""
    return json.loads(_impctl.paper_json())


def sweep(name: str, start: float, stop: float, count: int, config: Optional[str] = None,
          set: Overrides = None) -> dict:
    """Eigenvalues of the three methods as one value varies (Fig. 2 is ``sweep("eps_B", -0.8, 0.8, 161)``).

    Args:
        name: ``eps_M``, ``eps_B``, ``eps_K`` or any numeric config key (``im.integration_step``).
        start, stop, count: ``count`` values from ``start`` to ``stop``, both included.

    Returns:
        ``values`` (count,), ``methods`` (["DB-IC", "PB-IC", "IM-IC"]), ``eigenvalues``
        (count, 3, 4) complex, the model's pair first and then the controller's (as in the CSV
        of ``--sweep``), and ``max_real`` (count, 3).
    """
    return _call(_impctl.sweep, config or "", _sets(set), name, float(start), float(stop), int(count))


def closed_loop(method: str, config: Optional[str] = None, set: Overrides = None):
    """A (4 x 4) and B (4 x 3) of a 1-D closed loop, X = [x_m, x_p, xdot_m, xdot_p], V = [x_0, xdot_0, F_int].

    Args:
        method: ``"db"``, ``"pb"`` or ``"im"``.
    """
    return _call(_impctl.closed_loop, config or "", _sets(set), method)


@dataclass
class SimulationResult:
    """One controller's run of a contact scenario; arrays have one row per control sample, and a column
    per joint of the arm (the planar task: 2) or per task axis (the planar task: x, y; a rotational
    axis' column is its component of the rotation vector [rad], its force a moment [N m])."""

    method: str                  #: "DB-IC", "PB-IC" or "IM-IC"
    key: str                     #: "db", "pb" or "im"
    metrics: dict                #: as in ``impctl simulate --json`` (docs/simulation.md)
    t: np.ndarray                #: (n,) [s]
    q: np.ndarray                #: (n, joints) [rad]
    qdot: np.ndarray             #: (n, joints) [rad/s]
    x: np.ndarray                #: (n, axes) end effector [m]
    xdot: np.ndarray             #: (n, axes) [m/s]
    x_model: np.ndarray          #: (n, axes) the ideal impedance against the same wall [m]
    x0: np.ndarray               #: (n, axes) the virtual trajectory [m]
    force: np.ndarray            #: (n, axes) true F_int, on the wall [N]
    force_model: np.ndarray      #: (n, axes) the ideal impedance's F_int against the same wall [N]
    force_measured: np.ndarray   #: (n, axes) as the controller saw it [N]
    tau: np.ndarray              #: (n, joints) applied torque [N m]
    reference: np.ndarray        #: (n, axes) the controller's task reference (NaN for DB-IC) [m]
    in_contact: np.ndarray       #: (n,) bool
    x0_depth: np.ndarray         #: (n,) x_0's depth beyond the wall [m] (> 0: inside)
    phases: list                 #: x_0's inside phases: dicts of sample indices begin, end, hold_begin, hold_end
    task_axes: str               #: the columns' axes, "x,y" or as the scenario's task.axes ("x,y,z,rx,ry,rz")
    holding: np.ndarray          #: (n,) bool: the guard's hold was applied (guard.enabled)
    fault_injected: np.ndarray   #: (n,) bool: an injected measurement fault acted (fault.kind)

    @property
    def impedance_error(self) -> np.ndarray:
        """|p - p_model| per sample [m]: over the translational axes only, as the metrics'
        rms_impedance_error and peak_impedance_error (a rotational column is in rad; the
        orientation's error is metrics["rms_orientation_error"], on SO(3))."""
        translational = [i for i, a in enumerate(self.task_axes.split(",")) if a in ("x", "y", "z")]
        d = self.x[:, translational] - self.x_model[:, translational]
        return np.sqrt(np.sum(d * d, axis=1))


Scenario = Union[None, str, Mapping[str, object]]


def _scenario(scenario: Scenario):
    """(text or path, is_text): a dict is sent as JSON, which is YAML; None is the built-in scenario."""
    if scenario is None:
        return "", True
    if isinstance(scenario, Mapping):
        return json.dumps(scenario, default=lambda o: o.tolist() if isinstance(o, np.ndarray) else str(o)), True
    return str(scenario), False


def simulate(scenario: Scenario = None, controller: str = "all", set: Overrides = None):
    """A contact scenario: the paper's planar task of Sec. 5 (Figs. 4-9), the Panda's, any arm's.

    Args:
        scenario: a scenario YAML file (``configs/paper-2d-*.yaml``, ``configs/panda-wall.yaml``;
            x, x0, ... have a column per task axis, a rotational one the rotation vector's
            component [rad]); or a scenario built in Python as a dict of sections in the same
            schema, ``{"base": "configs/paper-2d-nominal.yaml", "wall": {"stiffness": 2e5}}``
            (``base``: a file it changes, relative to the working directory); or ``None``, the
            paper's nominal scenario.
        controller: ``"db"``, ``"pb"``, ``"im"``, or ``"all"``.
        set: overrides, ``{"wall.stiffness": 2e5, "robot.end_mass": 8}``.

    Returns:
        A :class:`SimulationResult`, or for ``"all"`` a list of three (DB-IC, PB-IC, IM-IC).
    """
    text, is_text = _scenario(scenario)
    runs = _call(_impctl.simulate, text, is_text, _sets(set), controller)
    results = []
    for r in runs:
        fields = {k: r[k] for k in ("t", "q", "qdot", "x", "xdot", "x_model", "x0", "force", "force_model", "force_measured",
                                    "tau", "reference", "in_contact", "x0_depth", "phases", "task_axes",
                                    "holding", "fault_injected")}
        results.append(SimulationResult(method=r["method"], key=r["key"], metrics=json.loads(r["metrics_json"]),
                                        **fields))
    return results if controller == "all" else results[0]


def scenario_yaml(scenario: Scenario = None, set: Overrides = None) -> str:
    """The resolved scenario (every key) as YAML, as ``impctl simulate --print-config`` prints it."""
    text, is_text = _scenario(scenario)
    return _call(_impctl.scenario_yaml, text, is_text, _sets(set))


def scene(scenario: Scenario = None, set: Overrides = None) -> dict:
    """The run's scene as ``impctl simulate --json`` prints it under ``"scene"``: the arms (their
    models as the scenario names them, and their joint names), the task axes, and the wall
    (``point`` and ``normal`` in W, ``stiffness``, ``damping``)."""
    text, is_text = _scenario(scenario)
    return json.loads(_call(_impctl.scene_json, text, is_text, _sets(set)))


def robot(model: str, tip: str = None, site: str = None, base: str = None, at=None, task: str = None,
          gravity=None, armature=None) -> dict:
    """A robot model as impctl reads it, and its terms at one configuration, as ``impctl robot
    --json`` prints them (schema ``impctl.robot/1``, docs/robots.md).

    Args:
        model: a URDF (``.urdf``, through KDL), an MJCF (``.xml``, through MuJoCo) or
            ``"paper-two-link"`` (the closed forms of the paper's arm).
        tip: the URDF's end-effector link; site: the MJCF's end-effector site; base: the URDF's
            base link (default: its root).
        at: the configuration q1..qn [rad or m] (default: the middle of each joint's range).
        task: task axes for the task-space inertia, from ``"x,y,z,rx,ry,rz"`` (default ``"x,y,z"``,
            ``"x,y"`` for two joints).
        gravity: [gx, gy, gz] [m/s^2] (default: the MJCF's, or [0, 0, -9.81]).
        armature: URDF only, rotor inertia per joint [kg m^2], added to H.

    Returns:
        A dict: ``joints`` (names, types, limits), ``bodies``, ``q``, ``p_WE``, ``R_WE``, ``J_WE``
        (6 x n), ``H``, ``h_gravity`` and ``task`` (``lambda``, ``principal_values``,
        ``principal_axes``, or ``singular``). Matrices are lists of rows; ``np.array`` takes them.
    """
    at_list = None if at is None else [float(v) for v in np.ravel(at)]
    gravity_list = None if gravity is None else [float(v) for v in np.ravel(gravity)]
    armature_list = [] if armature is None else [float(v) for v in np.ravel(armature)]
    return json.loads(_call(_impctl.robot_json, str(model), tip or "", site or "", base or "", at_list, task or "",
                            gravity_list, armature_list))


def init_scenario(model: str, tip: str = None, site: str = None, mjcf: str = None, mjcf_site: str = None,
                  task: str = "x,y,z,rx,ry,rz", wall_axis=None, **numbers) -> dict:
    """A first scenario for an arm from its robot file, as ``impctl init`` writes it (docs/robots.md,
    "Your own arm"; the rules are in include/impctl/sim/initial_scenario.hpp).

    Args:
        model: a URDF (``.urdf``) or an MJCF (``.xml``); tip: the URDF's end-effector link; site:
            the MJCF's site.
        mjcf, mjcf_site: a URDF's arm as an MJCF for the MuJoCo plant (default: the ``.xml`` of the
            same name beside it; ``"none"``: no MuJoCo plant).
        task: ``"x,y,z"`` or ``"x,y,z,rx,ry,rz"``; wall_axis: [nx, ny, nz] from the end effector to the
            wall (default: horizontally outward from the base).
        numbers: ``wall_distance`` [m], ``depth`` [m], ``slide`` [m], ``frequency`` [rad/s],
            ``damping_ratio``, each with the command line's default.

    Returns:
        A dict: ``text`` (the scenario's YAML, to write to a file for :func:`simulate` and
        :func:`load_scenario`), ``start_rule``, ``q_start``, ``sigma_min``, ``sigma_max``,
        ``wall_point``, ``wall_normal``, ``mass_translation``, ``mass_rotation``, ``lambda_translation``,
        ``lambda_rotation``, ``mjcf`` and ``notes``.
    """
    axis = None if wall_axis is None else [float(v) for v in np.ravel(wall_axis)]
    return dict(_impctl.init_scenario(str(model), tip or "", site or "", mjcf or "", mjcf_site or "", task, axis,
                                      **{k: float(v) for k, v in numbers.items()}))


# ---- the building blocks ------------------------------------------------------------------------
# The C++ objects themselves, each owning its data (made once): a loop over them runs the code
# ``impctl simulate`` runs. Arrays in and out are numpy arrays; a wrong size or value raises
# ConfigError naming the argument. A block's object is for one thread at a time (make one per
# thread); its heavy calls release the GIL. docs/python.md describes each.

RobotModel = _impctl.RobotModel
ImpedanceModel = _impctl.ImpedanceModel
TaskAxes = _impctl.TaskAxes
ScenarioParts = _impctl.ScenarioParts
Controller = _impctl.Controller
ControllerOutput = _impctl.ControllerOutput
Plant = _impctl.Plant
PlantState = _impctl.PlantState
ForceSensor = _impctl.ForceSensor
IdealImpedance = _impctl.IdealImpedance
Metrics = _impctl.Metrics


def load_scenario(scenario: Scenario = None, set: Overrides = None) -> ScenarioParts:
    """A scenario loaded and validated as ``impctl simulate`` loads it, to take its parts from.

    Args:
        scenario: a scenario YAML file (the planar task, ``configs/paper-2d-*.yaml``, or the task
            for any arm, ``configs/panda-wall.yaml``), a dict of sections, or ``None`` (the
            paper's nominal scenario), as for :func:`simulate`.
        set: overrides, ``{"guard.enabled": True}``.

    Returns:
        A :class:`ScenarioParts`: ``belief()`` and ``arm()`` (RobotModel: what the controllers
        believe, the true arm), ``controller(method, guarded=None)``, ``plant("builtin" |
        "mujoco")``, ``force_sensor()``, ``reference()`` (the ideal impedance against the wall,
        whose ``metrics()`` computes a run's metrics), ``impedance_model(step=None)``, and the
        settings (``q_start``, ``control_period``, ``plant_step``, ``samples``, ``task_axes``, ...).
    """
    text, is_text = _scenario(scenario)
    return ScenarioParts(text, is_text, _sets(set))


def _finish(self: Metrics, diverged: bool = False, diverged_at: float = 0.0, status: str = "ok") -> dict:
    """The run's metrics, the dict ``impctl simulate --json`` prints under ``metrics``. What only
    the loop knows is passed: whether it diverged, when, and its status text."""
    return json.loads(self.finish_json(diverged, diverged_at, status))


Metrics.finish = _finish


__all__ = ["ConfigError", "SimulationResult", "RobotModel", "ImpedanceModel", "TaskAxes", "ScenarioParts", "Controller",
           "ControllerOutput", "Plant", "PlantState", "ForceSensor", "IdealImpedance", "Metrics", "load_scenario",
           "analyze", "analyze_sampled", "closed_loop", "init_scenario", "paper", "robot", "scenario_yaml", "scene", "simulate",
           "sweep", "sweep_scenarios", "tune", "SweepTable", "__version__", "git_commit"]


from .sweeps import SweepTable, sweep_scenarios  # noqa: E402  (after _sets, which it uses)
