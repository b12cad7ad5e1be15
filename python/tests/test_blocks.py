"""The building blocks in Python: a loop over them reproduces impctl simulate; each block against
an independent computation (a second backend, finite differences, a closed form, the law written
out in numpy); their errors; and the GIL released in the heavy calls."""

import json
import math
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import impctl

CLI = os.environ["IMPCTL_CLI"]
SOURCE = os.environ["IMPCTL_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SOURCE, "examples"))
import python_loop  # noqa: E402  (examples/python_loop.py)


def path(*parts):
    return os.path.join(SOURCE, *parts)


@pytest.fixture(autouse=True)
def in_the_source_tree(monkeypatch):
    """robot.model in a scenario names its file from the working directory, as for the command."""
    monkeypatch.chdir(SOURCE)


def cli_metrics(scenario, method, plant, sets=()):
    cmd = [CLI, "simulate", scenario, "--controller", method, "--plant", plant, "--json"]
    for s in sets:
        cmd += ["--set", s]
    out = subprocess.run(cmd, cwd=SOURCE, capture_output=True, text=True, check=True).stdout
    return json.loads(out)["runs"][0]["metrics"]


# ---- the loop of examples/python_loop.py against impctl simulate -----------------------------------

@pytest.mark.parametrize("scenario, method, plant, sets", [
    ("configs/panda-wall.yaml", "im", "mujoco", []),  # the case: the guard on, as shipped
    ("configs/paper-2d-nominal.yaml", "pb", "builtin", ["guard.enabled=true"]),
    ("configs/paper-2d-double-load.yaml", "db", "mujoco",
     ["simulation.computation_delay=2", "sensor.noise_std=0.5", "sensor.cutoff_hz=50", "sensor.delay_samples=1"]),
])
def test_a_python_loop_over_the_blocks_gives_impctl_simulates_metrics(scenario, method, plant, sets):
    mine = python_loop.run(path(scenario), method, plant, sets)
    theirs = cli_metrics(path(scenario), method, plant, sets)
    assert mine == theirs  # every metric, to the last bit: the same code in the same order
    assert theirs["contact_losses"] >= 0 and theirs["rms_impedance_error"] > 0.0


def test_the_example_prints_the_metrics_and_names_a_bad_option():
    env = dict(os.environ)
    run = subprocess.run([sys.executable, path("examples", "python_loop.py"), path("configs", "panda-wall.yaml"), "--json"],
                         cwd=SOURCE, capture_output=True, text=True, env=env, check=True)
    assert json.loads(run.stdout) == cli_metrics(path("configs", "panda-wall.yaml"), "im", "mujoco")
    bad = subprocess.run([sys.executable, path("examples", "python_loop.py"), path("configs", "panda-wall.yaml"),
                          "--set", "impedance.damping=-1"], cwd=SOURCE, capture_output=True, text=True, env=env)
    assert bad.returncode == 2 and bad.stdout == ""
    assert "impctl: error: impedance.damping" in bad.stderr


def test_a_scenario_with_what_the_blocks_do_not_model_is_refused_by_the_loop():
    parts = impctl.load_scenario(path("configs", "paper-2d-nominal.yaml"), set={"fault.kind": "nan_force"})
    assert parts.not_in_blocks == ["fault.kind"]
    with pytest.raises(impctl.ConfigError, match="fault.kind"):
        python_loop.run(path("configs", "paper-2d-nominal.yaml"), "im", "builtin", ["fault.kind=nan_force"])


# ---- each block against an independent computation -------------------------------------------------

def test_robot_model_terms_through_kdl_equal_mujocos_and_the_jacobian_its_finite_differences():
    kdl = impctl.RobotModel(path("models", "panda.urdf"), tip="panda_link8")
    mj = impctl.RobotModel(path("models", "panda.xml"), site="panda_link8")
    assert (kdl.backend, mj.backend) == ("kdl", "mujoco")
    assert kdl.joint_names == mj.joint_names and kdl.joint_count == 7
    rng = np.random.default_rng(17)
    limits = kdl.joint_limits
    q = limits[:, 0] + (limits[:, 1] - limits[:, 0]) * rng.uniform(0.2, 0.8, 7)
    qdot = rng.uniform(-1, 1, 7)
    a, b = kdl.compute(q, qdot), mj.compute(q, qdot)
    for term, tol in (("X_WE", 1e-9), ("J_WE", 1e-9), ("V_WE", 1e-9), ("H", 1e-6), ("h", 1e-6), ("Jdot_qdot_WE", 1e-6)):
        assert np.max(np.abs(a[term] - b[term])) < tol, term
    # J's translational rows against central differences of p_WE
    eps = 1e-6
    fd = np.column_stack([(kdl.kinematics(q + eps * e)["p_WE"] - kdl.kinematics(q - eps * e)["p_WE"]) / (2 * eps)
                          for e in np.eye(7)])
    assert np.max(np.abs(fd - a["J_WE"][:3])) < 1e-8
    assert np.allclose(a["V_WE"], a["J_WE"] @ qdot, atol=1e-12)
    assert np.allclose(a["H"], a["H"].T, atol=1e-12) and np.all(np.linalg.eigvalsh(a["H"]) > 0)
    # gravity alone at rest: h(q, 0) is the gradient of the potential, sum m g z_com
    assert np.allclose(kdl.gravity_W, [0, 0, -9.81])


def test_the_impedance_models_exact_step_is_the_closed_form_of_a_damped_oscillator():
    # M = 1, B = 35, K = 625: omega = 25 rad/s, zeta = 0.7, from x = 0.01, at rest, x_0 = 0, F = 0
    imp = impctl.ImpedanceModel([[1.0]], [[35.0]], [[625.0]], 1e-3)
    x, xd = np.array([0.01]), np.array([0.0])
    for _ in range(100):
        x, xd = imp.step(x, xd, [0.0], [0.0], [0.0])
    w, z, t = 25.0, 0.7, 0.1
    wd = w * math.sqrt(1 - z * z)
    closed = 0.01 * math.exp(-z * w * t) * (math.cos(wd * t) + z * w / wd * math.sin(wd * t))
    assert x[0] == pytest.approx(closed, abs=1e-14)
    # the acceleration, by hand
    acc = imp.acceleration([0.002], [0.1], [0.005], [0.0], [3.0])
    assert acc[0] == pytest.approx(625 * 0.003 + 35 * (-0.1) - 3.0, abs=1e-12)
    assert imp.scheme == "exact" and imp.step_size == 1e-3 and imp.size == 1


def test_db_ic_update_is_eq_3_written_out_with_the_models_terms():
    parts = impctl.load_scenario(path("configs", "paper-2d-nominal.yaml"))
    controller, belief, reference = parts.controller("db"), parts.belief(), parts.ideal()
    assert (belief.backend, parts.arm().backend) == ("analytic", "analytic")
    panda = impctl.load_scenario(path("configs", "panda-wall.yaml"))
    assert (panda.belief().backend, panda.arm().backend, panda.belief().joint_count) == ("kdl", "kdl", 7)
    imp = parts.impedance_model()
    axes = parts.task_axes
    rng = np.random.default_rng(3)
    q = parts.q_start + rng.uniform(-0.05, 0.05, 2)
    qdot, f, t = rng.uniform(-0.3, 0.3, 2), rng.uniform(-20, 20, 2), 0.7
    controller.reset(q, qdot, f, 0.0)
    out = controller.update(q, qdot, f, t)
    r = belief.compute(q, qdot)
    j = r["J_WE"][:2]
    x0, xd0 = reference.x0(t)
    x, xd = r["p_WE"][:2], j @ qdot
    xdd = np.linalg.solve(imp.mass, imp.stiffness @ (x0 - x) + imp.damping @ (xd0 - xd) - f)
    tau = j.T @ f + r["h"] + r["H"] @ np.linalg.solve(j, xdd - r["Jdot_qdot_WE"][:2])
    assert np.allclose(out.tau, tau, rtol=1e-10, atol=1e-9)
    assert not out.has_reference and np.isnan(out.q_d).all() and out.jacobian["status"] == "regular"
    assert list(axes.names) == ["x", "y"]


def test_pb_and_im_give_a_joint_reference_whose_pose_is_their_task_reference():
    parts = impctl.load_scenario(path("configs", "paper-2d-nominal.yaml"))
    arm = parts.belief()
    q = parts.q_start
    for method in ("pb", "im"):
        c = parts.controller(method)
        c.reset(q, np.zeros(2), np.zeros(2), 0.0)
        out = c.update(q, np.zeros(2), np.zeros(2), 0.2)
        assert out.has_reference and out.ik_status == "ok"
        assert np.allclose(arm.kinematics(out.q_d)["p_WE"][:2], out.x_d, atol=1e-9)


def test_the_guard_from_python_holds_on_a_nan_force_until_reset():
    parts = impctl.load_scenario(path("configs", "guarded-nominal.yaml"))
    assert parts.guard_enabled
    bare, guarded = parts.controller("pb", guarded=False), parts.controller("pb")
    assert (bare.guarded, guarded.guarded) == (False, True)
    q, zero = parts.q_start, np.zeros(2)
    guarded.reset(q, zero, zero, 0.0)
    out = guarded.update(q, zero, [float("nan"), 0.0], 0.001)
    assert out.guard["fault"] != "none" and out.guard["holding"]
    assert np.isfinite(out.tau).all()
    still = guarded.update(q, zero, zero, 0.002)
    assert still.guard["holding"]  # latched
    guarded.reset(q, zero, zero, 0.003)
    assert not guarded.update(q, zero, zero, 0.004).guard["holding"]
    # the bare method passes the NaN through: the guard is what stops it
    bare.reset(q, zero, zero, 0.0)
    assert not np.isfinite(bare.update(q, zero, [float("nan"), 0.0], 0.001).tau).all()


def test_the_plants_split_step_is_a_whole_step_and_its_data_its_own():
    parts = impctl.load_scenario(path("configs", "paper-2d-nominal.yaml"))
    for engine in ("builtin", "mujoco"):
        a, b = parts.plant(engine), parts.plant(engine)
        for p in (a, b):
            p.reset(parts.q_start)
        s0 = a.sense()
        again = a.sense()  # sensing twice changes nothing
        assert np.array_equal(s0.q, again.q) and np.array_equal(s0.X_WE, again.X_WE)
        tau = s0.bias + np.array([1.0, -0.5])
        a.advance(tau, steps=10)
        for _ in range(10):
            b.advance(tau)
        assert np.array_equal(a.sense().q, b.sense().q)
        assert a.time == pytest.approx(10 * parts.plant_step)
        assert not np.array_equal(a.sense().q, s0.q)
        # holding the weight at rest, the arm stays: h is gravity (none in the plane) plus zero
        a.reset(parts.q_start)
        a.advance(a.sense().bias, steps=100)
        assert np.max(np.abs(a.sense().q - parts.q_start)) < 1e-9


def test_the_ideal_reference_starts_where_the_end_effector_is_and_settles_on_the_wall():
    parts = impctl.load_scenario(path("configs", "paper-2d-nominal.yaml"))
    plant, reference = parts.plant(), parts.ideal()
    plant.reset(parts.q_start)
    s = plant.sense()
    reference.start(s.X_WE)
    assert np.allclose(reference.x, s.X_WE[:2, 3]) and not reference.in_contact
    reference.advance(0.0, steps=round(1.0 / parts.plant_step))
    # x_0 is 5 mm into the wall from 0.2 s to 1 s, sliding along it: across the wall the model and
    # the wall are two springs in series, K (x_0 - x) = K_e (x - x_wall)
    x0, _ = reference.x0(1.0)
    assert reference.in_contact and reference.x0_inside(1.0) and not reference.x0_inside(1.5)
    assert reference.x0_depth(1.0) == pytest.approx(x0[0] - 0.5, abs=1e-15) and reference.x0_depth(1.5) < 0
    k = parts.impedance_model().stiffness[0, 0]
    k_e = parts.wall["stiffness"]
    assert k_e == impctl.scene(path("configs", "paper-2d-nominal.yaml"))["wall"]["stiffness"]
    f = reference.force(1.0)[0]
    assert f == pytest.approx(k * (x0[0] - reference.x[0]), rel=1e-3)
    assert f == pytest.approx(k * k_e / (k + k_e) * (x0[0] - 0.5), rel=1e-3)


def test_a_commanded_controller_fed_the_tasks_x0_is_the_scenarios_controller():
    parts = impctl.load_scenario(path("configs", "paper-2d-nominal.yaml"))
    reference = parts.ideal()
    for method in ("db", "pb", "im"):
        own, commanded = parts.controller(method), parts.controller(method, commanded=True)
        assert (own.commanded, commanded.commanded) == (False, True)
        assert np.array_equal(commanded.x0[0], reference.x0(0.0)[0])  # it starts at the task's x_0(0)
        plant = parts.plant()
        plant.reset(parts.q_start)
        s = plant.sense()
        for c in (own, commanded):
            c.reset(s.q, s.qdot, [0.0, 0.0], 0.0)
        for k in range(400):
            t = k * parts.control_period
            s = plant.sense()
            f = parts.task_axes.select(s.contact_W)
            commanded.command(*reference.x0(t))
            a, b = own.update(s.q, s.qdot, f, t), commanded.update(s.q, s.qdot, f, t)
            assert np.array_equal(a.tau, b.tau), (method, k)
            plant.advance(a.tau, steps=round(parts.control_period / parts.plant_step))


def rotation(v):
    """exp of a rotation vector (Rodrigues), written out: independent of impctl's so3."""
    angle = float(np.linalg.norm(v))
    k = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]]) / angle
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def test_a_commanded_x0_is_where_the_arm_settles_in_free_space():
    """Regulation on the Panda, out of contact: at rest K (x_0 (-) x) = 0, so x = x_0, every method."""
    parts = impctl.load_scenario(path("configs", "panda-wall.yaml"))
    normal = parts.wall["normal"]
    for method in ("db", "pb", "im"):
        plant, c = parts.plant(), parts.controller(method, commanded=True)
        plant.reset(parts.q_start)
        s = plant.sense()
        goal = parts.task_axes.coordinates(s.X_WE)
        goal[:3] += -0.03 * normal + 0.02 * np.cross(normal, [0.0, 0.0, 1.0])  # away from the wall and along it
        goal[3:] += [0.05, -0.05, 0.0]  # and turned [rad]
        c.reset(s.q, s.qdot, np.zeros(6), 0.0, tau_measured=s.bias)
        c.command(goal)
        tau = s.bias
        for k in range(1500):
            s = plant.sense()
            tau = c.update(s.q, s.qdot, np.zeros(6), k * parts.control_period, tau_measured=tau).tau
            plant.advance(tau, steps=round(parts.control_period / parts.plant_step))
        X = plant.sense().X_WE
        assert not plant.sense().in_contact
        assert np.max(np.abs(X[:3, 3] - goal[:3])) < 1e-4, (method, X[:3, 3] - goal[:3])
        # the orientation: the angle of R_goal^T R, R_goal = exp(the commanded rotation vector)
        turn = np.clip((np.trace(rotation(goal[3:]).T @ X[:3, :3]) - 1.0) / 2.0, -1.0, 1.0)
        assert math.acos(turn) < 1e-3, (method, math.acos(turn))


# ---- errors, as the C++ API names them -------------------------------------------------------------

def test_bad_input_raises_config_error_naming_the_argument():
    parts = impctl.load_scenario(path("configs", "panda-wall.yaml"))
    c = parts.controller("im")
    cases = [
        (lambda: c.update(np.zeros(6), np.zeros(7), np.zeros(6), 0.0), "q = 6 entries: must have 7 (one per joint"),
        (lambda: c.update(np.zeros(7), np.zeros(7), np.zeros(3), 0.0), "f_int = 3 entries: must have 6"),
        (lambda: c.update(np.zeros(7), "fast", np.zeros(6), 0.0), "qdot = 'fast': must be 7 numbers"),
        (lambda: parts.controller("xx"), "method = 'xx': must be one of db, pb, im"),
        (lambda: c.command(np.zeros(6)), "commanded = false: this controller follows the scenario's x_0(t)"),
        (lambda: parts.controller("im", commanded=True).command(np.zeros(3)), "x0 = 3 entries: must have 6"),
        (lambda: parts.controller("db", commanded=True).command([0, 0, np.nan, 0, 0, 0]), "x0 = (a vector with NaN or inf): must be finite"),
        (lambda: parts.plant("ode"), "engine = 'ode': must be builtin or mujoco"),
        (lambda: parts.plant().advance(np.zeros(7), steps=0), "steps = 0: must be an integer in [1, 1e8]"),
        (lambda: parts.ideal().start(np.eye(3)), "X_WE = an array of 9 numbers: must be a 4 x 4"),
        (lambda: impctl.ImpedanceModel([[1.0]], [[-1.0]], [[1.0]], 1e-3), "damping = [-1]: must be positive definite"),
        (lambda: impctl.ImpedanceModel([[1.0]], [[1.0]], [[1.0]], 0.0), "step = 0: must be > 0 [s]"),
        (lambda: impctl.ImpedanceModel(np.eye(2), np.eye(3), np.eye(2), 1e-3), "damping = an array of shape 3 x 3: must be 2 x 2"),
        (lambda: impctl.TaskAxes("x,w"), "axes = 'x,w'"),
        (lambda: impctl.RobotModel(path("models", "panda.urdf"), tip="nowhere"), "tip"),
        (lambda: impctl.RobotModel(path("models", "panda.urdf"), tip="panda_link8").compute(np.zeros(7), np.zeros(2)),
         "qdot = 2 entries: must have 7"),
    ]
    for call, text in cases:
        with pytest.raises(impctl.ConfigError) as e:
            call()
        assert text in str(e.value), (text, str(e.value))
        assert e.value.errors and isinstance(e.value, ValueError)


def test_a_bad_scenario_is_named_as_the_command_line_names_it():
    with pytest.raises(impctl.ConfigError) as e:
        impctl.load_scenario(path("configs", "panda-wall.yaml"), set={"wall.stiffness": -5, "guard.max_torque": "x"})
    cli = subprocess.run([CLI, "simulate", path("configs", "panda-wall.yaml"), "--set", "wall.stiffness=-5",
                          "--set", "guard.max_torque=x"], cwd=SOURCE, capture_output=True, text=True)
    assert cli.returncode == 2
    assert str(e.value).splitlines() == cli.stderr.strip().splitlines()


def test_a_scenario_that_is_not_a_file_is_an_error_not_the_defaults(tmp_path):
    """A folder, /dev/null or an empty file read as an empty document ran the built-in defaults."""
    empty = tmp_path / "empty.yaml"
    empty.write_text("# nothing yet\n")
    for scenario, why in ((str(tmp_path), "must be a YAML file; this is a folder"),
                          ("/dev/null", "must be a YAML file; this is a character device"),
                          (str(empty), "must hold a YAML document; the file is empty")):
        with pytest.raises(impctl.ConfigError, match=why):
            impctl.load_scenario(scenario)
        with pytest.raises(impctl.ConfigError, match=why):
            impctl.simulate(scenario)


# ---- the GIL ---------------------------------------------------------------------------------------

def test_a_plants_steps_release_the_gil():
    """A thread counts while another steps the plant: it advances only if the stepping thread let go
    of the GIL (held, the counter could move only between the calls)."""
    parts = impctl.load_scenario(path("configs", "paper-2d-nominal.yaml"))
    plant = parts.plant()
    plant.reset(parts.q_start)
    tau = plant.sense().bias
    count, stop = [0], threading.Event()

    def counter():
        while not stop.is_set():
            count[0] += 1
            time.sleep(0)

    t = threading.Thread(target=counter)
    t.start()
    try:
        during = []
        for _ in range(5):
            before = count[0]
            plant.advance(tau, steps=20000)  # about 0.05-0.2 s of RK4 in C++
            during.append(count[0] - before)
    finally:
        stop.set()
        t.join()
    assert sum(during) > 50, during


# ---- one object, one thread at a time -------------------------------------------------------------

def from_threads(threads, calls, work):
    """Each of `threads` threads calls work() `calls` times, all starting together: (the results,
    the calls refused as in use). Any other exception fails the test."""
    results, refused, lock = [], [0], threading.Lock()
    start, failures = threading.Barrier(threads), []

    def run():
        mine, busy = [], 0
        start.wait()
        try:
            for _ in range(calls):
                try:
                    mine.append(work())
                except RuntimeError as e:
                    if "in use by another thread" not in str(e):
                        raise
                    busy += 1
        except Exception as e:  # noqa: BLE001  (reported below)
            failures.append(e)
        with lock:
            results.extend(mine)
            refused[0] += busy

    pool = [threading.Thread(target=run) for _ in range(threads)]
    for t in pool:
        t.start()
    for t in pool:
        t.join()
    assert not failures, failures
    assert len(results) + refused[0] == threads * calls
    return results, refused[0]


def test_an_object_shared_by_two_threads_gives_right_answers_or_says_it_is_in_use():
    """One controller, one robot model, one plant from two threads at once: every answer is the one
    a single thread gets (a DB-IC shared this way gave 35 443 wrong torques in 40 000), and the
    calls that met the other thread inside the object are refused, naming it."""
    parts = impctl.load_scenario(path("configs", "panda-wall.yaml"))
    q, qdot, f = parts.q_start, np.full(7, 0.1), np.array([5.0, -2.0, 1.0, 0.1, 0.0, -0.1])
    controller = parts.controller("db", guarded=False)
    controller.reset(q, qdot, f)
    tau = controller.update(q, qdot, f, 0.5).tau
    torques, _ = from_threads(2, 3000, lambda: controller.update(q, qdot, f, 0.5).tau)
    assert torques and all(np.array_equal(t, tau) for t in torques)

    model = parts.belief()
    h = model.compute(q, qdot)["H"]
    inertias, _ = from_threads(2, 3000, lambda: model.compute(q, qdot)["H"])
    assert inertias and all(np.array_equal(x, h) for x in inertias)

    for engine in ("mujoco", "builtin"):
        plant = parts.plant(engine)
        plant.reset(q)
        bias = plant.sense().bias
        # no crash (the MuJoCo plant stepped from two threads segfaulted) and the steps all taken
        done, _ = from_threads(2, 300, lambda: plant.advance(bias, steps=5))
        assert plant.time == pytest.approx(len(done) * 5 * plant.step)


def test_a_second_thread_inside_a_busy_object_is_refused_by_name():
    """While one thread is inside a plant's long advance, another's call is refused at once with the
    object's name; once the first is out, the second thread's calls go through."""
    parts = impctl.load_scenario(path("configs", "paper-2d-nominal.yaml"))
    plant = parts.plant()
    plant.reset(parts.q_start)
    bias = plant.sense().bias
    inside = threading.Thread(target=lambda: plant.advance(bias, steps=400000))  # about 0.5 s of RK4
    inside.start()
    refusals = []
    while inside.is_alive() and not refusals:
        try:
            plant.sense()
        except RuntimeError as e:
            refusals.append(str(e))
    inside.join()
    assert refusals and refusals[0].startswith("impctl.Plant: in use by another thread"), refusals
    assert plant.sense().q.shape == (2,)  # free again, from this thread


@pytest.mark.parametrize("guarded", [False, True])
@pytest.mark.parametrize("method", ["db", "pb", "im"])
def test_an_update_before_reset_is_an_error(method, guarded):
    """A bare PB-IC updated before reset commanded 24 kN m: every method, bare or guarded, refuses."""
    parts = impctl.load_scenario(path("configs", "paper-2d-nominal.yaml"))
    c = parts.controller(method, guarded=guarded)
    q, qdot, f = parts.q_start, np.zeros(2), np.zeros(2)
    with pytest.raises(RuntimeError, match=r"impctl.Controller.update: called before reset\(\)"):
        c.update(q, qdot, f, 0.0)
    c.reset(q, qdot, f)
    out = c.update(q, qdot, f, 0.0)
    assert np.isfinite(out.tau).all() and np.abs(out.tau).max() < 1e3


def test_the_loop_in_docs_python_md_runs_and_gives_the_commands_metrics():
    with open(path("docs", "python.md"), encoding="utf-8") as f:
        text = f.read()
    code = text.split("```python\n", 1)[1].split("```", 1)[0]
    run = subprocess.run([sys.executable, "-c", code], cwd=SOURCE, capture_output=True, text=True, check=True)
    import ast
    assert ast.literal_eval(run.stdout.strip()) == cli_metrics(path("configs", "panda-wall.yaml"), "im", "mujoco")


def test_the_readmes_python_example_runs_as_its_comments_say():
    with open(path("README.md"), encoding="utf-8") as f:
        text = f.read()
    code = text.split("## Using the Python package", 1)[1].split("```python\n", 1)[1].split("```", 1)[0]
    run = subprocess.run([sys.executable, "-c", code], cwd=SOURCE, capture_output=True, text=True, check=True)
    assert run.stdout.strip().splitlines()[-1] == "['plant.mass = -1: must be a finite number > 0 [kg]']"


def test_metrics_without_an_output_carry_nothing_over_from_the_sample_before():
    parts = impctl.load_scenario(path("configs", "guarded-nominal.yaml"))
    plant, reference, c = parts.plant(), parts.ideal(), parts.controller("pb")
    plant.reset(parts.q_start)
    s = plant.sense()
    reference.start(s.X_WE)
    c.reset(s.q, s.qdot, np.zeros(2), 0.0)
    held = c.update(s.q, s.qdot, [float("nan"), 0.0], 0.001)  # the guard latches and holds
    assert held.guard["holding"]
    x, f = parts.task_axes.coordinates(s.X_WE), np.zeros(2)
    args = (x, reference.x, f, f, held.tau, False, False, False)
    with_output, then_none = reference.metrics(), reference.metrics()
    with_output.add(0.0, *args, held)
    with_output.add(0.001, *args, held)
    then_none.add(0.0, *args, held)
    then_none.add(0.001, *args)
    assert with_output.finish()["guard"]["held_cycles"] == 2
    assert then_none.finish()["guard"]["held_cycles"] == 1


def test_metrics_refuse_a_sample_off_the_control_instants_or_off_the_references_phases():
    # the counts are over x_0's phases, known by sample index: a loop that skips a control instant
    # or passes an x0_inside that is not its reference's would be counted wrong, so it is refused
    parts = impctl.load_scenario(path("configs", "paper-2d-nominal.yaml"))
    plant, reference = parts.plant(), parts.ideal()
    plant.reset(parts.q_start)
    s = plant.sense()
    reference.start(s.X_WE)
    x, f, tau = parts.task_axes.coordinates(s.X_WE), np.zeros(2), np.zeros(2)
    m = reference.metrics()
    m.add(0.0, x, reference.x, f, f, tau, False, False, reference.x0_inside(0.0))
    dt = parts.control_period
    with pytest.raises(ValueError, match=r"t = 0\.002: this Metrics' sample 1 is at k dt = 0\.001"):
        m.add(2 * dt, x, reference.x, f, f, tau, False, False, reference.x0_inside(2 * dt))
    with pytest.raises(ValueError, match=r"x0_inside = True at t = 0\.001 s: this reference's x_0 is outside"):
        m.add(dt, x, reference.x, f, f, tau, False, False, True)
    assert m.samples == 1  # nothing half-added
    m.add(dt, x, reference.x, f, f, tau, False, False, reference.x0_inside(dt))
    assert m.samples == 2


def test_a_runs_phases_and_x0_depth_are_the_ones_its_metrics_count_in():
    # the heavy tool rebounds in the hold (a loss); the departures on the ramp out are not losses.
    # Counted here from the run's arrays and phases, apart from the library's own count
    model = {"robot.model": path("models", "panda.urdf"), "guard.enabled": False}
    r = impctl.simulate(path("configs", "panda-wall-heavy-tool.yaml"), controller="db", set=model)
    assert [(p["hold_begin"], p["hold_end"]) for p in r.phases] == [(300, 1101), (2300, 3101)]
    inside = np.flatnonzero(r.x0_depth > 0)
    assert inside[0] == r.phases[0]["begin"] and inside[-1] == r.phases[-1]["end"] - 1
    deepest = r.x0_depth.max()
    assert deepest == pytest.approx(0.01, abs=1e-12)  # task.depth
    left = np.flatnonzero(r.in_contact[:-1] & ~r.in_contact[1:]) + 1
    in_holds = [k for k in left if any(p["hold_begin"] <= k < p["hold_end"] for p in r.phases)]
    on_ramps = [k for k in left if any(p["hold_end"] <= k < p["end"] for p in r.phases)]
    assert len(in_holds) == r.metrics["contact_losses"] == 2
    assert len(on_ramps) == 2  # the planned departures
    assert all(np.all(r.x0_depth[p["hold_begin"]:p["hold_end"]] >= deepest - 1e-9) for p in r.phases)


def test_a_runs_impedance_error_is_the_translation_as_its_metrics():
    # the Panda's columns mix m (x, y, z) and rad (rx, ry, rz): the error is over the first three,
    # so that its RMS and peak are the metrics'
    model = {"robot.model": path("models", "panda.urdf"), "simulation.duration": 0.6}
    r = impctl.simulate(path("configs", "panda-wall.yaml"), controller="pb", set=model)
    assert r.task_axes == "x,y,z,rx,ry,rz"
    e = r.impedance_error
    assert e.max() == pytest.approx(r.metrics["peak_impedance_error"], rel=1e-12)
    assert np.sqrt(np.mean(e * e)) == pytest.approx(r.metrics["rms_impedance_error"], rel=1e-12)
    planar = impctl.simulate(path("configs", "paper-2d-nominal.yaml"), controller="db", set={"simulation.duration": 0.6})
    assert planar.task_axes == "x,y"
    assert planar.impedance_error.max() == pytest.approx(planar.metrics["peak_impedance_error"], rel=1e-12)
