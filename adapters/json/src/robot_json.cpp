#include "impctl/json/robot_json.hpp"

#include <cmath>

#include "impctl/json/analysis_json.hpp"
#include "impctl/robot/task_space_inertia.hpp"

namespace impctl::io {

namespace {

nlohmann::json limit_json(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json vector_json(const Eigen::VectorXd& v) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

}  // namespace

nlohmann::json robot_json(const RobotModel& model, const std::string& backend, const JointVector& q,
                          const TaskAxes& axes, const std::vector<NamedPose>& poses) {
  RobotData d = model.make_data();
  model.compute(q, JointVector::Zero(model.joint_count()), d);
  const TaskSpaceInertia lambda = task_space_inertia(d, axes);
  const bool singular = lambda.inverse_condition < kSingularInverseCondition;
  double total_mass = 0.0;
  for (const BodyInfo& b : model.bodies()) total_mass += b.mass;
  nlohmann::json j;
  j["schema"] = "impctl.robot/1";
  j["impctl"] = version_json();
  j["model"] = {{"source", model.source()}, {"backend", backend}, {"base", model.base_frame()},
                {"tip", model.tip_frame()}, {"gravity_W", vector_json(model.gravity_W())}};
  for (const JointInfo& ji : model.joints()) {
    j["joints"].push_back({{"name", ji.name}, {"type", joint_type_name(ji.type)},
                           {"position_min", limit_json(ji.position_min)}, {"position_max", limit_json(ji.position_max)},
                           {"velocity_max", limit_json(ji.velocity_max)}, {"effort_max", limit_json(ji.effort_max)}});
  }
  for (const BodyInfo& b : model.bodies()) {
    j["bodies"].push_back({{"name", b.name}, {"mass", b.mass}, {"com_B", vector_json(b.com_B)}});
  }
  j["total_mass"] = total_mass;
  for (const NamedPose& p : poses) j["poses"].push_back({{"name", p.name}, {"q", vector_json(p.q)}});
  j["q"] = vector_json(q);
  j["p_WE"] = vector_json(d.X_WE.translation());
  j["R_WE"] = matrix_json(d.X_WE.linear());
  j["J_WE"] = matrix_json(d.J_WE);
  j["H"] = matrix_json(d.H);
  j["h_gravity"] = vector_json(d.h);
  j["task"] = {{"axes", axes.to_string()}, {"singular", singular}, {"inverse_condition", lambda.inverse_condition}};
  if (!singular) {
    j["task"]["lambda"] = matrix_json(lambda.lambda);
    j["task"]["principal_values"] = vector_json(lambda.principal_values);
    j["task"]["principal_axes"] = matrix_json(lambda.principal_axes);
  }
  return j;
}

}  // namespace impctl::io
