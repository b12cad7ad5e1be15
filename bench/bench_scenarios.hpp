#pragma once
// What the benchmarks run on: the paper's planar task and the Panda wall task (configs/), the
// Panda's model through either adapter, and the inputs a controller is fed, recorded from a
// closed-loop run of the same task and method (what a real loop sees, contact included).

#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "impctl/control/controller_io.hpp"
#include "impctl/method.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "impctl/yaml/overrides.hpp"
#include "impctl/yaml/scenario_config.hpp"

namespace impctl::bench {

/// configs/paper-2d-nominal.yaml (the paper's Sec. 5 task)
inline RobotScenario paper_task(const std::vector<yaml::Override>& sets = {}) {
  const auto r = yaml::ScenarioSource::from_file(IMPCTL_SOURCE_DIR "/configs/paper-2d-nominal.yaml").load(sets);
  if (!r.ok()) throw std::runtime_error("paper-2d-nominal.yaml: " + r.errors.front().message());
  return r.scenario;
}

enum class PandaModel { kKdl = 0, kMujoco = 1 };
inline const char* panda_model_name(PandaModel m) { return m == PandaModel::kKdl ? "KDL" : "MuJoCo"; }

/// configs/panda-wall.yaml, the arm (plant and belief) from models/panda.urdf through KDL or
/// models/panda.xml through MuJoCo
inline RobotScenario panda_wall_task(PandaModel model, std::vector<yaml::Override> sets = {}) {
  std::ifstream in(IMPCTL_SOURCE_DIR "/configs/panda-wall.yaml");
  std::optional<std::string> text = std::string(std::istreambuf_iterator<char>(in), {});
  if (!in && !in.eof()) throw std::runtime_error("panda-wall.yaml: cannot be read");
  // the MJCF names the end effector by its site, not by the URDF's tip link
  const std::string tip = "  tip: panda_link8\n";
  if (model == PandaModel::kMujoco && text->find(tip) != std::string::npos) {
    text->replace(text->find(tip), tip.size(), "  site: panda_link8\n");
  }
  // the file's paths are relative to the repository: made absolute, the benchmark runs anywhere
  std::vector<yaml::Override> files = {{"robot.mjcf", IMPCTL_SOURCE_DIR "/models/panda.xml"}};
  if (model == PandaModel::kMujoco) {
    files.push_back({"robot.model", IMPCTL_SOURCE_DIR "/models/panda.xml"});
  } else {
    files.push_back({"robot.model", IMPCTL_SOURCE_DIR "/models/panda.urdf"});
  }
  sets.insert(sets.begin(), files.begin(), files.end());
  const auto r = yaml::ScenarioSource::from_string(*text, IMPCTL_SOURCE_DIR "/configs/panda-wall.yaml").load(sets);
  if (!r.ok()) throw std::runtime_error("panda-wall.yaml: " + r.errors.front().message());
  return r.scenario;
}

/// The controller's inputs at every control instant of a run (its measured q, qdot, F_int, t)
inline std::vector<ControllerInput> recorded_inputs(const SimulationResult& run, int joints, int task_size) {
  std::vector<ControllerInput> in;
  in.reserve(run.samples.size());
  for (const auto& s : run.samples) {
    ControllerInput i(joints, task_size);
    i.q = s.q;
    i.qdot = s.qdot;
    i.F_int_W = s.force_measured;
    i.t = s.t;
    in.push_back(i);
  }
  return in;
}

inline std::vector<ControllerInput> recorded_inputs(const RobotScenario& s, Method method) {
  return recorded_inputs(run_robot_scenario(s, method), s.joint_count(), s.axes.size());
}

}  // namespace impctl::bench
