#pragma once
// A configuration a robot file names: an MJCF's <keyframe><key name="home" qpos="..."/>. The
// joints in the model's order (RobotModel::joints()), [rad] or [m].

#include <string>

#include "impctl/robot/joint_space.hpp"

namespace impctl {

struct NamedPose {
  std::string name;
  JointVector q;
};

}  // namespace impctl
