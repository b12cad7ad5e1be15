// The building blocks in Python (impctl.RobotModel, ImpedanceModel, TaskAxes, and a scenario's
// Controller, Plant, ForceSensor, IdealImpedance and Metrics): the C++ objects themselves, each
// Python object owning its C++ Model and its Data (made once, when the object is made), so that a
// Python loop calls the same code `impctl simulate` runs. Arrays in and out are numpy arrays
// (copies); a wrong size or a bad value raises impctl.ConfigError naming the argument, as the C++
// API's validation names the field. The heavy calls (a controller's update, a plant's steps, a
// model's terms, the reference's steps) release the GIL.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "impctl/control/commanded_trajectory.hpp"
#include "impctl/control/controller.hpp"
#include "impctl/json/analysis_json.hpp"
#include "impctl/mujoco/scenario_plant.hpp"
#include "impctl/robot_files/load_robot.hpp"
#include "impctl/sim/builtin_plant.hpp"
#include "impctl/sim/force_sensor.hpp"
#include "impctl/sim/ideal_impedance.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "impctl/sim/run_metrics.hpp"

namespace py = pybind11;

namespace impctl::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// ---- numpy in and out --------------------------------------------------------------------------

std::string text_of(const py::handle& o) { return py::str(py::repr(o)).cast<std::string>(); }

// a 1-D array of n numbers, or an error naming `field`; `what` says what the n are
template <class Vector>
Vector vector_arg(const py::handle& o, int n, const std::string& field, const std::string& what) {
  const Array a = Array::ensure(o);
  if (!a) fail({{field, text_of(o), "must be " + std::to_string(n) + " numbers (" + what + ")"}});
  if (a.ndim() != 1 || a.shape(0) != n) {
    std::string shape;
    for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? " x " : "") + std::to_string(a.shape(i));
    fail({{field, a.ndim() == 1 ? std::to_string(a.shape(0)) + " entries" : "an array of shape " + shape,
           "must have " + std::to_string(n) + " (" + what + ")"}});
  }
  Vector v(n);
  for (int i = 0; i < n; ++i) v(i) = a.at(i);
  return v;
}

// a square matrix of size m, or an error naming `field`
TaskMatrix matrix_arg(const py::handle& o, int m, const std::string& field, const std::string& what) {
  const Array a = Array::ensure(o);
  if (!a) fail({{field, text_of(o), "must be a " + std::to_string(m) + " x " + std::to_string(m) + " matrix (" + what + ")"}});
  if (a.ndim() != 2 || a.shape(0) != m || a.shape(1) != m) {
    std::string shape;
    for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? " x " : "") + std::to_string(a.shape(i));
    fail({{field, "an array of shape " + (shape.empty() ? std::string("()") : shape),
           "must be " + std::to_string(m) + " x " + std::to_string(m) + " (" + what + ")"}});
  }
  TaskMatrix t(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) t(i, j) = a.at(i, j);
  return t;
}

double finite_arg(double v, const std::string& field, const std::string& unit) {
  if (!std::isfinite(v)) fail({{field, format_number(v), "must be finite [" + unit + "]"}});
  return v;
}

template <class Derived>
py::array_t<double> vec(const Eigen::MatrixBase<Derived>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  auto w = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) w(i) = v(i);
  return a;
}

template <class Derived>
py::array_t<double> mat(const Eigen::MatrixBase<Derived>& m) {
  py::array_t<double> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto w = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t j = 0; j < a.shape(1); ++j) w(i, j) = m(i, j);
  return a;
}

Eigen::Isometry3d pose_arg(const py::handle& o, const std::string& field) {
  const Array a = Array::ensure(o);
  if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4) {
    fail({{field, a ? "an array of " + std::to_string(a.size()) + " numbers" : text_of(o),
           "must be a 4 x 4 homogeneous transform (E's pose in W)"}});
  }
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) x.matrix()(i, j) = a.at(i, j);
  return x;
}

TaskAxes axes_arg(const std::string& text, const std::string& field) {
  const auto axes = TaskAxes::parse(text);
  if (!axes) fail({{field, "'" + text + "'", "must be task axes from x, y, z, rx, ry, rz, comma-separated (\"x,y\")"}});
  if (const std::string why = axes->unsupported_reason(); !why.empty()) fail({{field, "'" + text + "'", why}});
  return *axes;
}

// ---- a robot model: its terms at (q, qdot) -----------------------------------------------------

// A robot model and one RobotData, made once: compute() fills it (no heap) and copies it out.
class PyRobotModel {
 public:
  PyRobotModel(std::shared_ptr<const RobotModel> model, std::string backend)
      : model_(std::move(model)), backend_(std::move(backend)), data_(model_->make_data()) {}

  static PyRobotModel load(const std::string& path, const std::string& tip, const std::string& site,
                           const std::string& base, const std::optional<std::vector<double>>& gravity,
                           const std::vector<double>& armature) {
    robot_files::RobotSource source{path, tip, site, base, std::nullopt, armature};
    if (gravity) {
      if (gravity->size() != 3) {
        fail({{"gravity", std::to_string(gravity->size()) + " values", "must be three numbers [gx, gy, gz] [m/s^2]"}});
      }
      source.gravity_W = Eigen::Vector3d((*gravity)[0], (*gravity)[1], (*gravity)[2]);
    }
    robot_files::RobotLoadResult r = robot_files::load_robot(source);
    if (!r.ok()) fail(r.errors);
    return PyRobotModel(std::move(r.model), r.backend);
  }

  const RobotModel& model() const { return *model_; }
  const std::shared_ptr<const RobotModel>& shared() const { return model_; }
  const std::string& backend() const { return backend_; }
  int joints() const { return model_->joint_count(); }

  JointVector q_arg(const py::handle& o, const char* field) const {
    return vector_arg<JointVector>(o, joints(), field, "one per joint");
  }

  // every term at (q, qdot)
  const RobotData& compute(const py::handle& q, const py::handle& qdot) {
    const JointVector q_ = q_arg(q, "q"), qdot_ = q_arg(qdot, "qdot");
    py::gil_scoped_release release;
    model_->compute(q_, qdot_, data_);
    return data_;
  }
  const RobotData& kinematics(const py::handle& q) {
    const JointVector q_ = q_arg(q, "q");
    py::gil_scoped_release release;
    model_->compute_kinematics(q_, data_);
    return data_;
  }

  Busy busy;  // compute, kinematics: one thread at a time (common.hpp)

 private:
  std::shared_ptr<const RobotModel> model_;
  std::string backend_;
  RobotData data_;
};

py::dict terms(const RobotData& d, bool dynamics) {
  py::dict t;
  t["q"] = vec(d.q);
  t["X_WE"] = mat(d.X_WE.matrix());
  t["p_WE"] = vec(d.X_WE.translation());
  t["R_WE"] = mat(d.X_WE.rotation());
  t["J_WE"] = mat(d.J_WE);
  if (dynamics) {
    t["qdot"] = vec(d.qdot);
    t["V_WE"] = vec(d.V_WE);
    t["Jdot_qdot_WE"] = vec(d.Jdot_qdot_WE);
    t["H"] = mat(d.H);
    t["h"] = vec(d.h);
  }
  return t;
}

// ---- a scenario's parts ------------------------------------------------------------------------

// A scenario file (or text) loaded and validated as `impctl simulate` loads it (the one loader,
// scenario_config.hpp). Every block made from it keeps it alive.
struct ScenarioParts {
  RobotScenario s;

  static std::shared_ptr<ScenarioParts> load(const std::string& scenario, bool is_text,
                                             const std::vector<std::string>& sets) {
    ParamErrors errors;
    const auto overrides = overrides_of(sets, errors);
    auto loaded = scenario_source(scenario, is_text).load(overrides);
    errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
    if (!errors.empty()) fail(errors);
    warn(loaded.warnings);
    auto parts = std::make_shared<ScenarioParts>();
    parts->s = std::move(loaded.scenario);
    return parts;
  }

  const SimulationSettings& simulation() const { return s.simulation; }
  const WallParams& wall() const { return s.wall; }
  const ImpedanceParams& impedance() const { return s.impedance; }
  const ForceSensorParams& sensor() const { return s.sensor; }
  const TaskAxes& axes() const { return s.axes; }
  bool guard_enabled() const { return s.guard_enabled; }
  std::shared_ptr<const RobotModel> arm() const { return scenario_plant(s); }
  std::shared_ptr<const RobotModel> belief() const { return scenario_belief(s); }
  JointVector q_start() const { return start_configuration(s).q; }
  std::shared_ptr<const VirtualTrajectory> trajectory() const {
    return std::make_shared<WallSlideTrajectory>(scenario_trajectory(s));
  }
  long samples() const {
    return static_cast<long>(std::floor(simulation().duration / simulation().control_period + 1e-9)) + 1;
  }
  /// the backend that reads a model file named as the scenario names it (load_robot.hpp)
  static std::string backend_of(const RobotFileName& f) {
    const auto ends = [&](const char* suffix) {
      const std::string x(suffix);
      return f.model.size() >= x.size() && f.model.compare(f.model.size() - x.size(), x.size(), x) == 0;
    };
    if (f.model.empty() || f.model == robot_files::kPaperTwoLink) return "analytic";
    return ends(".urdf") ? "kdl" : ends(".xml") ? "mujoco" : "?";
  }
  std::string arm_backend() const { return backend_of(s.robot_file); }
  std::string belief_backend() const { return backend_of(s.controller_file); }
  /// what a loop over the blocks would have to model beside them: a fault injection, a wrist sensor
  std::vector<std::string> not_in_blocks() const {
    std::vector<std::string> out;
    if (s.fault.kind != SensorFaultKind::kNone) out.push_back("fault.kind");
    if (s.wrist_sensor) out.push_back("sensor.wrist");
    return out;
  }
};

// ---- a controller: reset, update ---------------------------------------------------------------

class PyController {
 public:
  PyController(std::shared_ptr<const ScenarioParts> parts, Method method, bool guarded, bool commanded)
      : parts_(std::move(parts)) {
    if (commanded) {  // x_0 set by the caller, starting at the scenario's x_0(0)
      TaskVector x0, xd0;
      parts_->trajectory()->sample(0.0, x0, xd0);
      commanded_ = std::make_unique<CommandedTrajectory>(x0);
    }
    RobotScenario s = parts_->s;
    s.guard_enabled = guarded;
    robot_ = std::make_unique<RobotController>(s, method, commanded_.get());
    controller_ = &robot_->controller();
    guarded_ = guarded;
    data_ = std::make_unique<ControllerData>(controller_->make_data());
    in_ = controller_->make_input();
    out_ = controller_->make_output();
  }

  const ImpedanceController& controller() const { return *controller_; }
  bool guarded() const { return guarded_; }
  bool commanded() const { return commanded_ != nullptr; }

  // the next cycles' x_0, xdot_0 (a commanded controller only)
  void command(const py::handle& x0, const py::handle& xdot0) {
    const InUse use(busy, "Controller");
    const int m = controller_->task_size();
    const std::string what = "one per task axis " + controller_->task_axes().to_string();
    if (!commanded_) {
      fail({{"commanded", "false", "this controller follows the scenario's x_0(t); make it with "
                                   "parts.controller(method, commanded=True) to command x_0"}});
    }
    const TaskVector x = vector_arg<TaskVector>(x0, m, "x0", what + " [m, rad]");
    const TaskVector v = xdot0.is_none() ? TaskVector(TaskVector::Zero(m))
                                         : vector_arg<TaskVector>(xdot0, m, "xdot0", what + " [m/s, rad/s]");
    if (!x.allFinite() || !v.allFinite()) {
      fail({{x.allFinite() ? "xdot0" : "x0", "(a vector with NaN or inf)", "must be finite"}});
    }
    commanded_->set(x, v);
  }
  py::tuple commanded_x0() const {
    if (!commanded_) return py::make_tuple(py::none(), py::none());
    return py::make_tuple(vec(commanded_->x0()), vec(commanded_->xdot0()));
  }

  void set_input(const py::handle& q, const py::handle& qdot, const py::handle& f_int, double t,
                 double measurement_age, const py::handle& tau_measured) {
    const int n = controller_->joint_count(), m = controller_->task_size();
    in_.q = vector_arg<JointVector>(q, n, "q", "one per joint [rad or m]");
    in_.qdot = vector_arg<JointVector>(qdot, n, "qdot", "one per joint [rad/s or m/s]");
    in_.F_int_W = vector_arg<TaskVector>(f_int, m, "f_int", "one per task axis " + controller_->task_axes().to_string() + " [N]");
    in_.t = t;  // as the driver passes it: a NaN or a jump is the guard's to catch, not an error
    in_.measurement_age = measurement_age;
    in_.tau_measured = tau_measured.is_none()
                           ? JointVector(JointVector::Constant(n, std::numeric_limits<double>::quiet_NaN()))
                           : vector_arg<JointVector>(tau_measured, n, "tau_measured", "one per joint [N m]");
  }
  void reset() {
    py::gil_scoped_release release;
    controller_->reset(in_, *data_);
  }
  const ControllerOutput& update() {
    {
      py::gil_scoped_release release;
      controller_->update(in_, *data_, out_);
    }
    if (out_.not_reset) {
      throw std::runtime_error("impctl.Controller.update: called before reset(); reset(q, qdot, f_int) at the measured "
                               "state activates the controller (its internal model starts there)");
    }
    return out_;
  }

  Busy busy;  // command, reset, update: one thread at a time (common.hpp)

 private:
  std::shared_ptr<const ScenarioParts> parts_;
  std::unique_ptr<CommandedTrajectory> commanded_;  // before the controllers: it outlives them
  std::unique_ptr<RobotController> robot_;
  const ImpedanceController* controller_ = nullptr;
  bool guarded_ = false;
  std::unique_ptr<ControllerData> data_;
  ControllerInput in_;
  ControllerOutput out_;
};

py::dict guard_dict(const GuardDiagnostics& g, int joints) {
  const auto joints_of = [joints](std::uint32_t mask) {
    py::list l;
    for (int i = 0; i < joints; ++i) {
      if (mask & (1u << i)) l.append(i);
    }
    return l;
  };
  py::dict d;
  d["fault"] = std::string(fault_name(g.fault));
  d["holding"] = g.holding;
  d["torque_limited"] = joints_of(g.torque_limited);
  d["rate_limited"] = joints_of(g.rate_limited);
  d["reference_limited"] = joints_of(g.reference_limited);
  d["missed_cycles"] = g.missed_cycles;
  return d;
}

// ---- a plant: the split step -------------------------------------------------------------------

class PyPlant {
 public:
  PyPlant(std::shared_ptr<const ScenarioParts> parts, const std::string& engine) : parts_(std::move(parts)) {
    if (engine == "mujoco") {
      ParamErrors errors;
      plant_ = mujoco::make_mujoco_plant(parts_->s, errors);
      if (!plant_) fail(errors);
    } else if (engine == "builtin") {
      arm_ = parts_->arm();
      plant_ = std::make_unique<BuiltinPlant>(*arm_, parts_->wall(), parts_->simulation().plant_step);
    } else {
      fail({{"engine", "'" + engine + "'", "must be builtin or mujoco"}});
    }
    data_ = plant_->make_data();
    state_.emplace(plant_->joint_count());
  }

  const Plant& plant() const { return *plant_; }
  double time() const { return time_; }

  void reset(const py::handle& q, const py::handle& qdot) {
    const int n = plant_->joint_count();
    const JointVector q_ = vector_arg<JointVector>(q, n, "q", "one per joint [rad or m]");
    const JointVector qdot_ = qdot.is_none() ? JointVector(JointVector::Zero(n))
                                             : vector_arg<JointVector>(qdot, n, "qdot", "one per joint [rad/s or m/s]");
    const InUse use(busy, "Plant");
    py::gil_scoped_release release;
    plant_->reset(q_, qdot_, *data_);
    time_ = 0.0;
  }
  PlantState sense() {  // a copy, taken while in use
    const InUse use(busy, "Plant");
    py::gil_scoped_release release;
    plant_->sense(*data_, *state_);
    return *state_;
  }
  // `steps` plant steps, tau and F_ext_W held
  void advance(const py::handle& tau, const py::handle& f_ext, int steps) {
    const int n = plant_->joint_count();
    const JointVector tau_ = vector_arg<JointVector>(tau, n, "tau", "one per joint [N m or N]");
    const SpatialVector f = f_ext.is_none() ? SpatialVector(SpatialVector::Zero())
                                            : vector_arg<SpatialVector>(f_ext, 6, "F_ext_W", "force and moment in W [N, N m]");
    if (steps < 1 || steps > 100000000) {
      fail({{"steps", std::to_string(steps), "must be an integer in [1, 1e8]"}});
    }
    const InUse use(busy, "Plant");
    py::gil_scoped_release release;
    for (int i = 0; i < steps; ++i) plant_->advance(tau_, f, *data_);
    time_ += steps * plant_->step();
  }

  Busy busy;  // reset, sense, advance: one thread at a time (common.hpp)

 private:
  std::shared_ptr<const ScenarioParts> parts_;
  std::shared_ptr<const RobotModel> arm_;  // the built-in plant's
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<PlantData> data_;
  std::optional<PlantState> state_;
  double time_ = 0.0;
};

// ---- the ideal impedance and the metrics -------------------------------------------------------

class PyIdeal {
 public:
  explicit PyIdeal(std::shared_ptr<const ScenarioParts> parts)
      : parts_(std::move(parts)), axes_(parts_->axes()), wall_(parts_->wall()), trajectory_(parts_->trajectory()),
        reference_(axes_, wall_, parts_->impedance(), *trajectory_, parts_->simulation().plant_step) {}

  void start(const py::handle& X_WE) {
    const Eigen::Isometry3d X = pose_arg(X_WE, "X_WE");
    const InUse use(busy, "IdealImpedance");
    state_ = reference_.start(X);
  }
  const IdealImpedanceState& state() const {
    if (!state_) throw py::value_error("IdealImpedance: start(X_WE) first, at the end effector's start pose");
    return *state_;
  }
  // `steps` steps from t (step i from t + i h)
  void advance(double t, int steps) {
    state();
    finite_arg(t, "t", "s");
    if (steps < 1 || steps > 100000000) fail({{"steps", std::to_string(steps), "must be an integer in [1, 1e8]"}});
    const double h = parts_->simulation().plant_step;
    const InUse use(busy, "IdealImpedance");
    py::gil_scoped_release release;
    for (int i = 0; i < steps; ++i) reference_.step(*state_, t + i * h);
  }
  py::tuple x0(double t) const {
    TaskVector x0, xd0;
    trajectory_->sample(finite_arg(t, "t", "s"), x0, xd0);
    return py::make_tuple(vec(x0), vec(xd0));
  }
  const IdealImpedance& ideal() const { return reference_; }
  const TaskAxes& axes() const { return axes_; }
  const ScenarioParts& parts() const { return *parts_; }

  Busy busy;  // start, advance and the reads of its state: one thread at a time (common.hpp)

 private:
  std::shared_ptr<const ScenarioParts> parts_;
  TaskAxes axes_;
  Wall wall_;
  std::shared_ptr<const VirtualTrajectory> trajectory_;
  IdealImpedance reference_;
  std::optional<IdealImpedanceState> state_;
};

// The metrics sample by sample (RunMetricsAccumulator), with the inside phases of x_0 from the
// reference's start pose.
class PyMetrics {
 public:
  explicit PyMetrics(const PyIdeal& r)
      : axes_(r.axes()), dt_(r.parts().simulation().control_period),
        max_error_(r.parts().simulation().max_model_error),
        max_orientation_error_(r.parts().simulation().max_model_orientation_error),
        acc_(dt_, &axes_, r.ideal().inside_phases(r.state().p_rest_WE, dt_, r.parts().samples())),
        sample_(make_sample(r.parts())) {}

  void add(double t, const py::handle& x, const py::handle& x_ideal, const py::handle& force,
           const py::handle& force_ideal, const py::handle& tau, bool in_contact, bool ideal_in_contact,
           bool x0_inside, const ControllerOutput* out) {
    const int m = axes_.size(), n = static_cast<int>(sample_.tau.size());
    const std::string task = "one per task axis " + axes_.to_string();
    // the samples must be the scenario's control instants, in order: the phases of x_0 (every
    // count's) are known by index, and a loop that skips or repeats one would be counted wrong
    const long k = acc_.samples();
    const double t_k = static_cast<double>(k) * dt_;
    if (!(std::abs(t - t_k) <= 1e-6 * dt_)) {
      throw py::value_error("t = " + format_number(t) + ": this Metrics' sample " + std::to_string(k) +
                            " is at k dt = " + format_number(t_k) +
                            " s; add one sample per control instant, in order, from t = 0");
    }
    if (x0_inside != acc_.inside_at(k)) {
      throw py::value_error(std::string("x0_inside = ") + (x0_inside ? "True" : "False") + " at t = " +
                            format_number(t) + " s: this reference's x_0 is " + (x0_inside ? "outside" : "inside") +
                            " the wall there; pass reference.x0_inside(t) of the reference that made this Metrics");
    }
    sample_.t = t;
    sample_.x = vector_arg<TaskVector>(x, m, "x", task);
    sample_.x_ideal = vector_arg<TaskVector>(x_ideal, m, "x_model", task);
    sample_.force = vector_arg<TaskVector>(force, m, "force", task + " [N]");
    sample_.force_ideal = vector_arg<TaskVector>(force_ideal, m, "force_model", task + " [N]");
    sample_.tau = vector_arg<JointVector>(tau, n, "tau", "one per joint [N m]");
    sample_.in_contact = in_contact;
    sample_.ideal_in_contact = ideal_in_contact;
    // what the controller did, as Simulation records it; no output: a bare sample, nothing carried over
    const ControllerOutput none;
    const ControllerOutput& o = out != nullptr ? *out : none;
    sample_.guard = o.guard;
    sample_.jacobian = o.jacobian;
    sample_.ik_iterations = o.has_reference ? o.ik_iterations : 0;
    sample_.ik_status = o.ik_status;
    acc_.add(sample_);
  }
  std::string finish(bool diverged, double diverged_at, const std::string& status) const {
    RunMetrics known;
    known.diverged = diverged;
    known.diverged_at = diverged_at;
    known.status = status;
    RunMetrics m = acc_.finish(known);
    settle_status(m, max_error_, max_orientation_error_);  // as impctl simulate's runs
    return io::to_json(m).dump();
  }
  long samples() const { return acc_.samples(); }

 private:
  static SimulationSample make_sample(const ScenarioParts& p) {
    SimulationSample s;
    s.tau = JointVector::Zero(p.arm()->joint_count());
    return s;
  }
  TaskAxes axes_;
  double dt_;
  double max_error_, max_orientation_error_;
  RunMetricsAccumulator acc_;
  SimulationSample sample_;
};

class PyForceSensor {
 public:
  explicit PyForceSensor(const ScenarioParts& p)
      : sensor_(p.sensor(), p.simulation().control_period), size_(p.axes().size()), axes_(p.axes().to_string()) {}
  py::array_t<double> measure(const py::handle& f) {
    return vec(sensor_.measure(vector_arg<TaskVector>(f, size_, "f", "one per task axis " + axes_ + " [N]")));
  }

 private:
  ForceSensor sensor_;
  int size_;
  std::string axes_;
};

Method method_arg(const std::string& key) {
  const auto m = method_from_key(key);
  if (!m) fail({{"method", "'" + key + "'", "must be one of db, pb, im"}});
  return *m;
}

}  // namespace

void bind_blocks(py::module_& m) {
  // ---- TaskAxes
  py::class_<TaskAxes>(m, "TaskAxes", "The end effector's coordinates a task acts on: x, y, z, rx, ry, rz of W.")
      .def(py::init([](const std::string& text) { return axes_arg(text, "axes"); }), py::arg("axes"))
      .def_property_readonly("size", &TaskAxes::size)
      .def_property_readonly("names",
                             [](const TaskAxes& a) {
                               std::vector<std::string> names;
                               for (int i = 0; i < a.size(); ++i) names.emplace_back(task_axis_name(a.axis(i)));
                               return names;
                             })
      .def("coordinates", [](const TaskAxes& a, const py::handle& X) { return vec(a.coordinates(pose_arg(X, "X_WE"))); },
           py::arg("X_WE"), "The task coordinates of a pose (rotational ones: the rotation vector's components).")
      .def("select",
           [](const TaskAxes& a, const py::handle& v) {
             return vec(a.select(vector_arg<SpatialVector>(v, 6, "v", "a spatial vector [linear; angular] in W")));
           },
           py::arg("v"), "A spatial vector's (a twist's, a wrench's) components along the task axes.")
      .def("__str__", &TaskAxes::to_string)
      .def("__repr__", [](const TaskAxes& a) { return "TaskAxes('" + a.to_string() + "')"; })
      .def("__eq__", [](const TaskAxes& a, const TaskAxes& b) { return a == b; });

  // ---- RobotModel
  py::class_<PyRobotModel>(m, "RobotModel",
                           "A robot model (URDF through KDL, MJCF through MuJoCo, or the paper's arm) and its terms.")
      .def(py::init(&PyRobotModel::load), py::arg("model"), py::arg("tip") = "", py::arg("site") = "",
           py::arg("base") = "", py::arg("gravity") = std::nullopt, py::arg("armature") = std::vector<double>{})
      .def_property_readonly("joint_count", &PyRobotModel::joints)
      .def_property_readonly("backend", &PyRobotModel::backend)
      .def_property_readonly("joint_names",
                             [](const PyRobotModel& r) {
                               std::vector<std::string> names;
                               for (const auto& j : r.model().joints()) names.push_back(j.name);
                               return names;
                             })
      .def_property_readonly("joint_limits",
                             [](const PyRobotModel& r) {
                               const int n = r.joints();
                               Eigen::MatrixXd l(n, 4);
                               for (int i = 0; i < n; ++i) {
                                 const JointInfo& j = r.model().joints()[static_cast<std::size_t>(i)];
                                 l.row(i) << j.position_min, j.position_max, j.velocity_max, j.effort_max;
                               }
                               return mat(l);
                             })
      .def_property_readonly("gravity_W", [](const PyRobotModel& r) { return vec(r.model().gravity_W()); })
      .def("compute",
           [](PyRobotModel& r, const py::handle& q, const py::handle& qdot) {
             const InUse use(r.busy, "RobotModel");  // until the terms are copied out
             return terms(r.compute(q, qdot), true);
           },
           py::arg("q"), py::arg("qdot"))
      .def("kinematics",
           [](PyRobotModel& r, const py::handle& q) {
             const InUse use(r.busy, "RobotModel");
             return terms(r.kinematics(q), false);
           },
           py::arg("q"));

  // ---- ImpedanceModel
  py::class_<ImpedanceModel>(m, "ImpedanceModel", "M xddot = K (x_0 (-) x) + B (xdot_0 - xdot) - F_int, and its step.")
      .def(py::init([](const py::handle& mass, const py::handle& damping, const py::handle& stiffness, double step,
                       const std::string& scheme, const std::optional<std::string>& axes) {
             const Array probe = Array::ensure(mass);
             const int size = axes ? axes_arg(*axes, "axes").size()
                                   : (probe && probe.ndim() == 2 ? static_cast<int>(probe.shape(0)) : 0);
             if (size < 1 || size > 6) {
               fail({{"mass", text_of(mass), "must be a square matrix of 1 to 6 rows (the task's size)"}});
             }
             ImpedanceParams p;
             p.mass = matrix_arg(mass, size, "mass", "M [kg]");
             p.damping = matrix_arg(damping, size, "damping", "B [N s/m]");
             p.stiffness = matrix_arg(stiffness, size, "stiffness", "K [N/m]");
             ParamErrors errors = axes ? p.validate("", axes_arg(*axes, "axes")) : p.validate("", size);
             if (!(step > 0.0) || !std::isfinite(step)) errors.push_back({"step", format_number(step), "must be > 0 [s]"});
             const auto s = scheme_from_key(scheme);
             if (!s) errors.push_back({"scheme", "'" + scheme + "'", "must be exact, rk4, euler or semi_implicit_euler"});
             if (!errors.empty()) fail(errors);
             return axes ? ImpedanceModel(p, step, *s, axes_arg(*axes, "axes")) : ImpedanceModel(p, step, *s);
           }),
           py::arg("mass"), py::arg("damping"), py::arg("stiffness"), py::arg("step"), py::arg("scheme") = "exact",
           py::arg("axes") = std::nullopt)
      .def_property_readonly("size", &ImpedanceModel::size)
      .def_property_readonly("step_size", [](const ImpedanceModel& i) { return i.step(); })
      .def_property_readonly("scheme", [](const ImpedanceModel& i) { return std::string(scheme_key(i.scheme())); })
      // as they act in W (the compliance frame's rotation applied)
      .def_property_readonly("mass", [](const ImpedanceModel& i) { return mat(i.mass_W()); })
      .def_property_readonly("damping", [](const ImpedanceModel& i) { return mat(i.damping_W()); })
      .def_property_readonly("stiffness", [](const ImpedanceModel& i) { return mat(i.stiffness_W()); })
      .def("acceleration",
           [](const ImpedanceModel& i, const py::handle& x, const py::handle& xdot, const py::handle& x0,
              const py::handle& xdot0, const py::handle& f_int) {
             const int n = i.size();
             return vec(i.acceleration(vector_arg<TaskVector>(x, n, "x", "the model's size"),
                                       vector_arg<TaskVector>(xdot, n, "xdot", "the model's size"),
                                       vector_arg<TaskVector>(x0, n, "x0", "the model's size"),
                                       vector_arg<TaskVector>(xdot0, n, "xdot0", "the model's size"),
                                       vector_arg<TaskVector>(f_int, n, "f_int", "the model's size")));
           },
           py::arg("x"), py::arg("xdot"), py::arg("x0"), py::arg("xdot0"), py::arg("f_int"))
      .def("step",
           [](const ImpedanceModel& i, const py::handle& x, const py::handle& xdot, const py::handle& x0,
              const py::handle& xdot0, const py::handle& f_int) {
             const int n = i.size();
             TaskVector x_ = vector_arg<TaskVector>(x, n, "x", "the model's size");
             TaskVector xd_ = vector_arg<TaskVector>(xdot, n, "xdot", "the model's size");
             i.step(x_, xd_, vector_arg<TaskVector>(x0, n, "x0", "the model's size"),
                    vector_arg<TaskVector>(xdot0, n, "xdot0", "the model's size"),
                    vector_arg<TaskVector>(f_int, n, "f_int", "the model's size"));
             return py::make_tuple(vec(x_), vec(xd_));
           },
           py::arg("x"), py::arg("xdot"), py::arg("x0"), py::arg("xdot0"), py::arg("f_int"),
           "(x, xdot) one step later, x_0, xdot_0 and F_int held.");

  // ---- a controller's output
  py::class_<ControllerOutput>(m, "ControllerOutput", "What a controller's update gives: the torque, its joint "
                                                      "reference (PB-IC, IM-IC) and the diagnostics.")
      .def_property_readonly("tau", [](const ControllerOutput& o) { return vec(o.tau); })
      .def_readonly("has_reference", &ControllerOutput::has_reference)
      .def_property_readonly("q_d", [](const ControllerOutput& o) { return vec(o.q_d); })
      .def_property_readonly("qdot_d", [](const ControllerOutput& o) { return vec(o.qdot_d); })
      .def_property_readonly("qddot_d", [](const ControllerOutput& o) { return vec(o.qddot_d); })
      .def_property_readonly("x_d", [](const ControllerOutput& o) { return vec(o.x_d); })
      .def_property_readonly("xdot_d", [](const ControllerOutput& o) { return vec(o.xdot_d); })
      .def_property_readonly("ik_status", [](const ControllerOutput& o) { return std::string(ik_status_name(o.ik_status)); })
      .def_readonly("ik_iterations", &ControllerOutput::ik_iterations)
      .def_property_readonly("jacobian",
                             [](const ControllerOutput& o) {
                               py::dict d;
                               d["status"] = std::string(jacobian_status_name(o.jacobian.status));
                               d["sigma_min"] = o.jacobian.sigma_min;
                               d["damping"] = o.jacobian.damping;
                               return d;
                             })
      .def_property_readonly("guard", [](const ControllerOutput& o) { return guard_dict(o.guard, static_cast<int>(o.tau.size())); });

  py::class_<PyController>(m, "Controller", "One method on a scenario's belief, with or without its guard.")
      .def_property_readonly("method", [](const PyController& c) { return std::string(method_key(c.controller().method())); })
      .def_property_readonly("guarded", &PyController::guarded)
      .def_property_readonly("commanded", &PyController::commanded)
      .def("command", &PyController::command, py::arg("x0"), py::arg("xdot0") = py::none(),
           "A commanded controller's x_0 and xdot_0 (default 0) for the next cycles, held.")
      .def_property_readonly("x0", &PyController::commanded_x0, "(x_0, xdot_0) as commanded; (None, None) if not")
      .def_property_readonly("joint_count", [](const PyController& c) { return c.controller().joint_count(); })
      .def_property_readonly("task_axes", [](const PyController& c) { return c.controller().task_axes(); })
      .def("reset",
           [](PyController& c, const py::handle& q, const py::handle& qdot, const py::handle& f_int, double t,
              const py::handle& tau_measured) {
             const InUse use(c.busy, "Controller");
             c.set_input(q, qdot, f_int, t, 0.0, tau_measured);
             c.reset();
           },
           py::arg("q"), py::arg("qdot"), py::arg("f_int"), py::arg("t") = 0.0, py::arg("tau_measured") = py::none(),
           "Activation at the measured state: the internal models start where the robot is.")
      .def("update",
           [](PyController& c, const py::handle& q, const py::handle& qdot, const py::handle& f_int, double t,
              double measurement_age, const py::handle& tau_measured) {
             const InUse use(c.busy, "Controller");
             c.set_input(q, qdot, f_int, t, measurement_age, tau_measured);
             return c.update();  // copied into the returned object, while in use
           },
           py::arg("q"), py::arg("qdot"), py::arg("f_int"), py::arg("t"), py::arg("measurement_age") = 0.0,
           py::arg("tau_measured") = py::none(), "One control cycle: a ControllerOutput.");

  // ---- a plant
  py::class_<PlantState>(m, "PlantState", "What the plant shows at its state (the first half of a step).")
      .def_property_readonly("q", [](const PlantState& s) { return vec(s.q); })
      .def_property_readonly("qdot", [](const PlantState& s) { return vec(s.qdot); })
      .def_property_readonly("X_WE", [](const PlantState& s) { return mat(s.X_WE.matrix()); })
      .def_property_readonly("V_WE", [](const PlantState& s) { return vec(s.V_WE); })
      .def_property_readonly("bias", [](const PlantState& s) { return vec(s.bias); })
      .def_property_readonly("contact_W", [](const PlantState& s) { return vec(s.contact_W); })
      .def_readonly("in_contact", &PlantState::in_contact)
      .def_readonly("has_wrist_load", &PlantState::has_wrist_load)
      .def_property_readonly("wrist_load_W", [](const PlantState& s) { return vec(s.wrist_load_W); });

  py::class_<PyPlant>(m, "Plant", "A scenario's true arm and wall as a plant with MuJoCo's split step.")
      .def_property_readonly("joint_count", [](const PyPlant& p) { return p.plant().joint_count(); })
      .def_property_readonly("step", [](const PyPlant& p) { return p.plant().step(); })
      .def_property_readonly("time", &PyPlant::time)
      .def_property_readonly("description", [](const PyPlant& p) { return std::string(p.plant().description()); })
      .def_property_readonly("gravity_W", [](const PyPlant& p) { return vec(p.plant().gravity_W()); })
      .def("reset", &PyPlant::reset, py::arg("q"), py::arg("qdot") = py::none())
      .def("sense", &PyPlant::sense, "The first half of a step: what the state shows (a PlantState copy).")
      .def("advance", &PyPlant::advance, py::arg("tau"), py::arg("F_ext_W") = py::none(), py::arg("steps") = 1,
           "The second half: `steps` steps with tau and F_ext_W held.");

  py::class_<PyForceSensor>(m, "ForceSensor", "The scenario's force sensor: noise, low-pass and delay, per sample.")
      .def("measure", &PyForceSensor::measure, py::arg("f"));

  py::class_<PyIdeal>(m, "IdealImpedance",
                          "The desired impedance itself against the scenario's wall, driven by its x_0(t).")
      .def("start", &PyIdeal::start, py::arg("X_WE"))
      .def("advance", &PyIdeal::advance, py::arg("t"), py::arg("steps") = 1)
      .def_property_readonly("x",
                             [](PyIdeal& r) {
                               const InUse use(r.busy, "IdealImpedance");
                               return vec(r.state().x);
                             })
      .def_property_readonly("xdot",
                             [](PyIdeal& r) {
                               const InUse use(r.busy, "IdealImpedance");
                               return vec(r.state().xdot);
                             })
      .def("force",
           [](PyIdeal& r, double t) {
             const InUse use(r.busy, "IdealImpedance");
             return vec(r.ideal().force(r.state(), t));
           },
           py::arg("t"))
      .def_property_readonly("in_contact",
                             [](PyIdeal& r) {
                               const InUse use(r.busy, "IdealImpedance");
                               return r.ideal().in_contact(r.state());
                             })
      .def("x0_inside",
           [](PyIdeal& r, double t) {
             const InUse use(r.busy, "IdealImpedance");
             return r.ideal().x0_inside(t, r.state().p_rest_WE);
           },
           py::arg("t"))
      .def("x0_depth",
           [](PyIdeal& r, double t) {
             const InUse use(r.busy, "IdealImpedance");
             return r.ideal().x0_depth(t, r.state().p_rest_WE);
           },
           py::arg("t"), "x_0(t)'s depth beyond the wall [m] (> 0: inside).")
      .def("x0", &PyIdeal::x0, py::arg("t"), "The virtual trajectory (x_0, xdot_0) at t.")
      .def("metrics",
           [](PyIdeal& r) {
             const InUse use(r.busy, "IdealImpedance");
             return std::make_unique<PyMetrics>(r);
           },
           "A Metrics for a run from this start, of the scenario's duration and control period.");

  py::class_<PyMetrics>(m, "Metrics", "A run's metrics computed sample by sample, as impctl simulate computes them.")
      .def("add", &PyMetrics::add, py::arg("t"), py::arg("x"), py::arg("x_model"), py::arg("force"),
           py::arg("force_model"), py::arg("tau"), py::arg("in_contact"), py::arg("model_in_contact"),
           py::arg("x0_inside"), py::arg("output") = nullptr)
      .def_property_readonly("samples", &PyMetrics::samples)
      .def("finish_json", &PyMetrics::finish, py::arg("diverged") = false, py::arg("diverged_at") = 0.0,
           py::arg("status") = "ok");

  py::class_<ScenarioParts, std::shared_ptr<ScenarioParts>>(m, "ScenarioParts")
      .def(py::init(&ScenarioParts::load), py::arg("scenario"), py::arg("is_text"), py::arg("sets"))
      .def_property_readonly("task_axes", &ScenarioParts::axes)
      .def_property_readonly("joint_count", [](const ScenarioParts& p) { return p.arm()->joint_count(); })
      .def_property_readonly("q_start", [](const ScenarioParts& p) { return vec(p.q_start()); })
      .def_property_readonly("duration", [](const ScenarioParts& p) { return p.simulation().duration; })
      .def_property_readonly("control_period", [](const ScenarioParts& p) { return p.simulation().control_period; })
      .def_property_readonly("plant_step", [](const ScenarioParts& p) { return p.simulation().plant_step; })
      .def_property_readonly("samples", &ScenarioParts::samples)
      .def_property_readonly("computation_delay", [](const ScenarioParts& p) { return p.simulation().computation_delay; })
      .def_property_readonly("divergence_speed", [](const ScenarioParts& p) { return p.simulation().divergence_speed; })
      .def_property_readonly("guard_enabled", &ScenarioParts::guard_enabled)
      .def_property_readonly("wall",
                             [](const ScenarioParts& p) {
                               const WallParams& w = p.wall();
                               py::dict d;
                               d["point"] = vec(w.point);
                               d["normal"] = vec(w.normal);
                               d["stiffness"] = w.stiffness;
                               d["damping"] = w.damping;
                               d["friction"] = w.friction;
                               return d;
                             })
      .def_property_readonly("not_in_blocks", &ScenarioParts::not_in_blocks)
      .def("belief", [](const ScenarioParts& p) { return PyRobotModel(p.belief(), p.belief_backend()); })
      .def("arm", [](const ScenarioParts& p) { return PyRobotModel(p.arm(), p.arm_backend()); })
      .def("controller",
           [](const std::shared_ptr<ScenarioParts>& p, const std::string& method, std::optional<bool> guarded,
              bool commanded) {
             return std::make_unique<PyController>(p, method_arg(method), guarded.value_or(p->guard_enabled()),
                                                   commanded);
           },
           py::arg("method"), py::arg("guarded") = std::nullopt, py::arg("commanded") = false)
      .def("plant", [](const std::shared_ptr<ScenarioParts>& p, const std::string& engine) {
             return std::make_unique<PyPlant>(p, engine);
           }, py::arg("engine") = "builtin")
      .def("force_sensor", [](const ScenarioParts& p) { return std::make_unique<PyForceSensor>(p); })
      .def("ideal", [](const std::shared_ptr<ScenarioParts>& p) { return std::make_unique<PyIdeal>(p); })
      .def("impedance_model",
           [](const ScenarioParts& p, std::optional<double> step, const std::string& scheme) {
             const auto s = scheme_from_key(scheme);
             if (!s) fail({{"scheme", "'" + scheme + "'", "must be exact, rk4, euler or semi_implicit_euler"}});
             const double h = step.value_or(p.simulation().control_period);
             if (!(h > 0.0) || !std::isfinite(h)) fail({{"step", format_number(h), "must be > 0 [s]"}});
             return ImpedanceModel(p.impedance(), h, *s, p.axes());
           },
           py::arg("step") = std::nullopt, py::arg("scheme") = "exact");
}

}  // namespace impctl::python
