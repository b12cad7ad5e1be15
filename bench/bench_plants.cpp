// The plants (issue 14):
//   BM_PlantStep   one plant step of the same arm and wall: the built-in plant (RK4 on the
//                  scenario's RobotModel), impctl's MuJoCo plant (mj_step1 + mj_step2 and what it
//                  reads back) and a bare mj_step on the very model that plant compiled; the arm
//                  held at its start pose by its own bias torque (out of contact)
//   BM_RealTime    one simulated second of the paper's task and of the Panda wall task, per method
//                  and plant, as impctl simulate runs it (the ideal impedance and the metrics
//                  included): the real-time factor is 1 s over its time
//   BM_PandaNative the Panda wall task's first second with DB-IC written the way a MuJoCo user
//                  would without impctl (native_db_ic below), against BM_RealTime's DB-IC run on
//                  the MuJoCo plant without the guard: same model, wall, step, period and law
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "bench_scenarios.hpp"
#include "impctl/mujoco/mujoco_plant.hpp"
#include "impctl/mujoco/scenario_plant.hpp"
#include "impctl/robot/so3.hpp"
#include "impctl/sim/builtin_plant.hpp"

namespace {

using namespace impctl;

enum class Task { kPaper = 0, kPanda = 1 };
enum class Engine { kBuiltin = 0, kMujocoPlant = 1, kBareMjStep = 2 };

struct TaskSetup {
  std::unique_ptr<RobotScenario> scenario;
  std::shared_ptr<const RobotModel> arm;  // the true arm (with the tool)
  JointVector q_start;
  WallParams wall;
  double step = 0.0;
};

TaskSetup make_task(Task task, double duration = 1.0) {
  TaskSetup t;
  const std::vector<yaml::Override> sets = {{"simulation.duration", std::to_string(duration)}};
  t.scenario = std::make_unique<RobotScenario>(task == Task::kPaper
                                                  ? bench::paper_task(sets)
                                                  : bench::panda_wall_task(bench::PandaModel::kKdl, sets));
  t.arm = scenario_plant(*t.scenario);
  t.q_start = start_configuration(*t.scenario).q;
  t.wall = t.scenario->wall;
  t.step = t.scenario->simulation.plant_step;
  return t;
}

std::unique_ptr<Plant> mujoco_plant(const TaskSetup& t) {
  return mujoco::make_mujoco_plant_or_throw(*t.scenario);
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// the MJCF a MujocoPlant compiled, compiled again (from memory)
std::unique_ptr<mjModel, ModelDeleter> compile(const std::string& xml) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "plant.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "plant.xml")], xml.data(), xml.size());
  char error[1000] = "";
  std::unique_ptr<mjModel, ModelDeleter> m(mj_loadXML("plant.xml", &vfs, error, sizeof error));
  mj_deleteVFS(&vfs);
  if (!m) throw std::runtime_error(std::string("MuJoCo: ") + error);
  return m;
}

// the arm's joints in the compiled plant: those its motors drive, in order
struct ArmIndex {
  std::vector<int> qpos, dof;
  explicit ArmIndex(const mjModel* m) {
    for (int a = 0; a < m->nu; ++a) {
      const int j = m->actuator_trnid[2 * a];
      qpos.push_back(m->jnt_qposadr[j]);
      dof.push_back(m->jnt_dofadr[j]);
    }
  }
};

void BM_PlantStep(benchmark::State& state) {
  const auto engine = static_cast<Engine>(state.range(0));
  const auto task = static_cast<Task>(state.range(1));
  const TaskSetup t = make_task(task);
  const SpatialVector no_wrench = SpatialVector::Zero();
  if (engine == Engine::kBareMjStep) {
    const auto plant = mujoco_plant(t);
    const auto m = compile(static_cast<const mujoco::MujocoPlant&>(*plant).xml());
    const std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
    const ArmIndex arm(m.get());
    for (std::size_t i = 0; i < arm.qpos.size(); ++i) d->qpos[arm.qpos[i]] = t.q_start(static_cast<int>(i));
    mj_forward(m.get(), d.get());
    for (auto _ : state) {
      for (std::size_t i = 0; i < arm.dof.size(); ++i) d->ctrl[i] = d->qfrc_bias[arm.dof[i]];  // the last step's bias
      mj_step(m.get(), d.get());
      benchmark::DoNotOptimize(d->qpos);
    }
  } else {
    std::unique_ptr<Plant> plant;
    if (engine == Engine::kBuiltin) {
      plant = std::make_unique<BuiltinPlant>(*t.arm, t.wall, t.step);
    } else {
      plant = mujoco_plant(t);
    }
    const auto data = plant->make_data();
    plant->reset(t.q_start, JointVector::Zero(t.q_start.size()), *data);
    PlantState sensed(plant->joint_count());
    for (auto _ : state) {
      plant->sense(*data, sensed);
      plant->advance(sensed.bias, no_wrench, *data);
      benchmark::DoNotOptimize(sensed.q.data());
    }
  }
  static const char* engines[] = {"built-in (RK4)", "impctl MuJoCo plant", "bare mj_step"};
  state.SetLabel(std::string(engines[state.range(0)]) + (task == Task::kPaper ? ", planar" : ", Panda"));
}
BENCHMARK(BM_PlantStep)->ArgsProduct({{0, 1, 2}, {0, 1}});

void BM_RealTime(benchmark::State& state) {
  const auto task = static_cast<Task>(state.range(0));
  const auto engine = static_cast<Engine>(state.range(1));
  const auto method = static_cast<Method>(state.range(2));
  TaskSetup t = make_task(task);
  // the guard off where it is on (the Panda's): the same law as BM_PandaNative
  t.scenario->guard_enabled = state.range(3) != 0;
  const std::unique_ptr<Plant> plant = engine == Engine::kMujocoPlant ? mujoco_plant(t) : nullptr;
  RunOptions options;
  options.keep_samples = false;
  double peak = 0.0;
  std::string status;
  for (auto _ : state) {
    const SimulationResult r = run_robot_scenario(*t.scenario, method, options, plant.get());
    peak = r.metrics.peak_force;
    status = r.metrics.status;
    benchmark::DoNotOptimize(peak);
  }
  if (status != "ok") state.SkipWithError(("the run's status: " + status).c_str());
  state.counters["simulated_s"] = 1.0;
  state.counters["peak_force_N"] = peak;
  state.SetLabel(std::string(method_key(method)) + (state.range(3) ? " guarded" : " bare") +
                 (task == Task::kPaper ? ", paper task" : ", Panda wall") +
                 (engine == Engine::kMujocoPlant ? ", MuJoCo plant" : ", built-in plant"));
}
BENCHMARK(BM_RealTime)
    ->ArgsProduct({{0}, {0, 1}, {0, 1, 2}, {0}})
    ->ArgsProduct({{1}, {0, 1}, {0, 1, 2}, {1}})
    ->Args({1, 1, 0, 0})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// ---- DB-IC the way a MuJoCo user would write it without impctl, on the Panda wall task:
// dynamic-size Eigen (allocating), mj_jacSite, mj_fullM, qfrc_bias, Jdot qdot by differencing J
// over a control period, the pseudo-inverse by an LDLT of J J^T, the posture in the null space
// by I - J^+ J, the contact force from mj_contactForce, MuJoCo's split step (mj_step1, the law,
// mj_step2) at each control instant and mj_step between them. x_0(t) is impctl's
// WallSlideTrajectory (the task's definition, not the controller's work).
struct NativeResult {
  double peak_force = 0.0;
  Eigen::Vector3d p_end = Eigen::Vector3d::Zero();
};

NativeResult native_db_ic(const RobotScenario& s, const mjModel* m, mjData* d, const WallSlideTrajectory& x0_of_t) {
  const ArmIndex arm(m);
  const int n = static_cast<int>(arm.dof.size());
  const int site = mj_name2id(m, mjOBJ_SITE, "impctl_ft");
  const int tip = mj_name2id(m, mjOBJ_GEOM, "impctl_tip");
  const int plate = mj_name2id(m, mjOBJ_GEOM, "impctl_plate");
  mj_resetData(m, d);
  for (int i = 0; i < n; ++i) d->qpos[arm.qpos[static_cast<std::size_t>(i)]] = s.q_start(i);
  mj_forward(m, d);
  const Eigen::MatrixXd M_d = s.impedance.mass, B_d = s.impedance.damping, K_d = s.impedance.stiffness;
  const Eigen::MatrixXd M_d_inv = M_d.inverse();
  const Eigen::VectorXd q_posture = s.q_start;
  const double T = s.simulation.control_period;
  const int steps_per_control = static_cast<int>(std::lround(T / s.simulation.plant_step));
  const int controls = static_cast<int>(std::lround(s.simulation.duration / T));
  Eigen::MatrixXd J_prev;
  NativeResult result;
  TaskVector x0(6), xdot0(6);
  for (int k = 0; k < controls; ++k) {
    // the contact wrench of the last step, the end effector's on the plate, at E, in W
    Eigen::VectorXd F = Eigen::VectorXd::Zero(6);
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      if (!((c.geom1 == tip && c.geom2 == plate) || (c.geom1 == plate && c.geom2 == tip))) continue;
      mjtNum local[6];
      mj_contactForce(m, d, i, local);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(c.frame);
      Eigen::Vector3d f = frame.transpose() * Eigen::Vector3d(local[0], local[1], local[2]);
      if (c.geom1 == plate) f = -f;
      F.head(3) += f;
      F.tail(3) += (Eigen::Map<const Eigen::Vector3d>(c.pos) - Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site)).cross(f);
    }
    result.peak_force = std::max(result.peak_force, F.head(3).norm());
    mj_step1(m, d);
    Eigen::VectorXd q(n), qdot(n), bias(n);
    for (int i = 0; i < n; ++i) {
      q(i) = d->qpos[arm.qpos[static_cast<std::size_t>(i)]];
      qdot(i) = d->qvel[arm.dof[static_cast<std::size_t>(i)]];
      bias(i) = d->qfrc_bias[arm.dof[static_cast<std::size_t>(i)]];
    }
    Eigen::MatrixXd jacp(3, m->nv), jacr(3, m->nv);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jp(3, m->nv), jr(3, m->nv);
    mj_jacSite(m, d, jp.data(), jr.data(), site);
    Eigen::MatrixXd J(6, n);
    for (int i = 0; i < n; ++i) {
      J.block(0, i, 3, 1) = jp.col(arm.dof[static_cast<std::size_t>(i)]);
      J.block(3, i, 3, 1) = jr.col(arm.dof[static_cast<std::size_t>(i)]);
    }
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> full(m->nv, m->nv);
    mj_fullM(m, full.data(), d->qM);
    Eigen::MatrixXd H(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) H(i, j) = full(arm.dof[static_cast<std::size_t>(i)], arm.dof[static_cast<std::size_t>(j)]);
    }
    const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
    const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
    x0_of_t.sample(k * T, x0, xdot0);
    const Eigen::Matrix3d R0 = so3_exp(Eigen::Vector3d(x0.tail<3>()));
    Eigen::VectorXd e(6);
    e.head(3) = x0.head<3>() - p;
    const Eigen::AngleAxisd r_err(R0 * R.transpose());
    e.tail(3) = r_err.angle() * r_err.axis();
    const Eigen::VectorXd V = J * qdot;
    // xddot* = M^-1 {K e + B (xdot_0 - V) - F}
    const Eigen::VectorXd xddot = M_d_inv * (K_d * e + B_d * (Eigen::VectorXd(xdot0) - V) - F);
    const Eigen::VectorXd Jdot_qdot = J_prev.size() ? Eigen::VectorXd((J - J_prev) / T * qdot) : Eigen::VectorXd::Zero(6);
    J_prev = J;
    const Eigen::MatrixXd J_pinv = J.transpose() * (J * J.transpose()).ldlt().solve(Eigen::MatrixXd::Identity(6, 6));
    const Eigen::VectorXd qddot = J_pinv * (xddot - Jdot_qdot);
    // tau = J^T F + h + H qddot + (I - J^+ J)^T [K_ns (q_ns - q) - D_ns qdot]
    const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n) - J_pinv * J;
    const Eigen::VectorXd posture = s.null_space.stiffness * (q_posture - q) - s.null_space.damping * qdot;
    const Eigen::VectorXd tau = J.transpose() * F + bias + H * qddot + N.transpose() * posture;
    for (int i = 0; i < n; ++i) d->ctrl[i] = tau(i);
    mj_step2(m, d);
    for (int j = 1; j < steps_per_control; ++j) mj_step(m, d);
  }
  result.p_end = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
  return result;
}

void BM_PandaNative(benchmark::State& state) {
  TaskSetup t = make_task(Task::kPanda);
  const auto plant = mujoco_plant(t);
  const auto m = compile(static_cast<const mujoco::MujocoPlant&>(*plant).xml());
  const std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  const RobotScenario& s = *t.scenario;
  const WallSlideTrajectory x0_of_t = scenario_trajectory(s);
  NativeResult r;
  for (auto _ : state) {
    r = native_db_ic(s, m.get(), d.get(), x0_of_t);
    benchmark::DoNotOptimize(r.peak_force);
  }
  state.counters["simulated_s"] = 1.0;
  state.counters["peak_force_N"] = r.peak_force;
  state.SetLabel("db, Panda wall, MuJoCo's functions and mj_step (no impctl)");
}
BENCHMARK(BM_PandaNative)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
