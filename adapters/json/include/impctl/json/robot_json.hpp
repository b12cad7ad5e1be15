#pragma once
// A robot model and its terms at one configuration as JSON (schema impctl.robot/1), shared by
// `impctl robot --json` and the Python package's impctl.robot().

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "impctl/robot/named_pose.hpp"
#include "impctl/robot/robot_model.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl::io {

/// Lambda is reported singular below this inverse condition of J H^-1 J^T: beyond it, Lambda's
/// largest eigenvalue is the inverse of roundoff.
inline constexpr double kSingularInverseCondition = 1e-10;

/// The joints, bodies and the terms at q (qdot = 0): p_WE, R_WE, J_WE, H, h (gravity), Lambda;
/// and the file's named poses (`poses`: [{name, q}], an MJCF's keyframes), when it has any.
nlohmann::json robot_json(const RobotModel& model, const std::string& backend, const JointVector& q,
                          const TaskAxes& axes, const std::vector<NamedPose>& poses = {});

}  // namespace impctl::io
