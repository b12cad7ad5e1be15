#pragma once
// What a robot model says about its joints and bodies: names, types, limits, masses. Read when a
// model is loaded (from a URDF's <limit>, an MJCF's range and actuator limits, or the analytic
// arm's parameters); plain data, not on the real-time path.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace impctl {

enum class JointType { kRevolute, kPrismatic };

constexpr const char* joint_type_name(JointType t) {
  return t == JointType::kRevolute ? "revolute" : "prismatic";
}

struct JointInfo {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  std::string name;
  JointType type = JointType::kRevolute;
  double position_min = -kInf;  ///< [rad] or [m]; -inf: unlimited (a continuous joint)
  double position_max = kInf;   ///< [rad] or [m]
  double velocity_max = kInf;   ///< [rad/s] or [m/s]; inf: not given
  double effort_max = kInf;     ///< [N m] or [N]; inf: not given
};

/// "" when `a` and `b` are the same joints in the same order (names and types), else the first
/// difference, "joint 3 is 'j3' (revolute) in <a_name> and 'k3' (prismatic) in <b_name>" or a
/// difference in count. Limits are not compared (a plant may drop them).
std::string joint_mismatch(const std::vector<JointInfo>& a, const std::string& a_name, const std::vector<JointInfo>& b,
                           const std::string& b_name);

/// `field`'s entry for the joint at `index` (0-based in code): joints are numbered from 1, as a
/// robot's makers and `impctl robot` number them, in every message and field a user reads
/// ("start.q[4]" is joint 4's entry, panda_joint4 on the Panda)
inline std::string joint_entry(std::string_view field, int index) {
  return std::string(field) + "[" + std::to_string(index + 1) + "]";
}

/// A body that moves with the joints (the fixed base is not one).
struct BodyInfo {
  std::string name;
  double mass = 0.0;                                     ///< [kg]
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();       ///< centre of mass in the body's frame [m]
};

}  // namespace impctl
