#pragma once
// One entry point for a robot model named by the user: a URDF (through KDL), an MJCF (through
// MuJoCo) or the paper's analytic arm. The command line (`impctl robot`) and the scenario loader
// (`robot.model`) both come here, so both accept the same files and say the same things.
//
//   model "models/panda.urdf" + tip "panda_link8"   -> KDL chain from the root (or `base`) to the tip
//   model "models/panda.xml"  + site "panda_link8"  -> MuJoCo, every hinge and slide joint, site E
//   model "paper-two-link"                          -> PlanarTwoLinkModel with the paper's arm

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "impctl/param_error.hpp"
#include "impctl/robot/named_pose.hpp"
#include "impctl/robot/robot_model.hpp"

namespace impctl::robot_files {

/// the name that selects the analytic planar arm instead of a file
inline constexpr const char* kPaperTwoLink = "paper-two-link";

struct RobotSource {
  std::string model;  ///< a .urdf or .xml path, or kPaperTwoLink
  std::string tip;    ///< URDF: the tip link (required)
  std::string site;   ///< MJCF: the site (required)
  std::string base;   ///< URDF: the base link (empty: the root)
  std::optional<Eigen::Vector3d> gravity_W;  ///< empty: the file's (MJCF) or (0, 0, -9.81) (URDF) or 0 (the paper's arm)
  std::vector<double> armature;  ///< URDF only: per joint [kg m^2]
};

struct RobotLoadResult {
  std::shared_ptr<const RobotModel> model;  ///< null when errors is not empty
  std::string backend;                      ///< "kdl", "mujoco" or "analytic"
  ParamErrors errors;                       ///< fields: `prefix` + model, tip, site, base, armature, gravity
  std::vector<NamedPose> poses;             ///< the file's named poses (an MJCF's keyframes)
  std::vector<std::string> notes;           ///< what was left out of the file to read it (mjcf_compat.hpp)
  bool ok() const { return errors.empty(); }
};

/// Not real-time (reads and compiles a file).
RobotLoadResult load_robot(const RobotSource& source, const std::string& prefix = "");

}  // namespace impctl::robot_files
