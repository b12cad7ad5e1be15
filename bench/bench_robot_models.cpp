// The cost of one RobotModel::compute (pose, J, Jdot qdot, H, h) for each backend on the same
// arm: the closed forms, KDL and MuJoCo on the paper's two-link arm, KDL and MuJoCo on the 7-joint
// Panda. tools/bench.sh prints each as a ratio against the closed forms' two-link compute of the
// same run.
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/robot_files/load_robot.hpp"

namespace {

using namespace impctl;

std::shared_ptr<const RobotModel> load(const std::string& name) {
  robot_files::RobotSource source;
  if (name == "paper-two-link") {
    source.model = name;
  } else {
    source.model = std::string(IMPCTL_SOURCE_DIR) + "/models/" + name;
    const bool urdf = name.size() > 5 && name.substr(name.size() - 5) == ".urdf";
    (urdf ? source.tip : source.site) = name.rfind("panda", 0) == 0 ? "panda_link8" : "tip";
  }
  return robot_files::load_robot(source).model;
}

void compute(benchmark::State& state, const std::string& name) {
  const std::shared_ptr<const RobotModel> model = load(name);
  if (!model) {
    state.SkipWithError(("cannot load " + name).c_str());
    return;
  }
  RobotData data = model->make_data();
  // 64 seeded states, cycled: no single configuration's cache luck
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<JointVector> q, qdot;
  for (int k = 0; k < 64; ++k) {
    JointVector a(model->joint_count()), b(model->joint_count());
    for (int i = 0; i < model->joint_count(); ++i) {
      a(i) = u(rng);
      b(i) = u(rng);
    }
    q.push_back(a);
    qdot.push_back(b);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    model->compute(q[k % 64], qdot[k % 64], data);
    benchmark::DoNotOptimize(data.H.data());
    ++k;
  }
}

BENCHMARK_CAPTURE(compute, closed_forms_two_link, std::string("paper-two-link"));
BENCHMARK_CAPTURE(compute, kdl_two_link, std::string("two_link.urdf"));
BENCHMARK_CAPTURE(compute, mujoco_two_link, std::string("two_link.xml"));
BENCHMARK_CAPTURE(compute, kdl_panda, std::string("panda.urdf"));
BENCHMARK_CAPTURE(compute, mujoco_panda, std::string("panda.xml"));

}  // namespace
