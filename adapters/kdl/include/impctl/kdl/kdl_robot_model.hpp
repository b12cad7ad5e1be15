#pragma once
// A URDF chain as a RobotModel, through Orocos KDL (1.5, Debian's liborocos-kdl-dev) and
// kdl_parser.
//
// The chain runs from `base_link` (W) to `tip_link` (E). Every term comes from a KDL solver:
//   X_WE        ChainFkSolverPos_recursive
//   J_WE        ChainJntToJacSolver (reference point E's origin, expressed in W)
//   Jdot qdot   ChainJntToJacDotSolver, hybrid representation (the same point and frame)
//   H           ChainDynParam::JntToMass, plus the armature (below)
//   h           ChainDynParam::JntToCoriolis + JntToGravity
// Joint limits come from the URDF's <limit> (a continuous joint is unlimited).
//
// What KDL does not take from a URDF (docs/robots.md):
// - joint armature (rotor inertia): a URDF has no field for it; give it in `armature`, which
//   is added to H's diagonal, or H lacks what an MJCF of the same arm has;
// - joint damping and friction (<dynamics>): not in h;
// - the root link's inertia: kdl_parser drops it. Harmless when the root is the fixed base
//   (it does not move), wrong if a URDF's root link is meant to move.
// - links beyond the tip: a hand attached after `tip_link` is not in the chain's dynamics.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "impctl/param_error.hpp"
#include "impctl/robot/robot_model.hpp"

namespace impctl::kdl {

struct KdlLoadOptions {
  std::string base_link;  ///< empty: the URDF's root link
  std::string tip_link;   ///< required: the end effector E
  /// [m/s^2] in W; default (0, 0, -9.81)
  std::optional<Eigen::Vector3d> gravity_W;
  /// rotor inertia per joint [kg m^2 or kg], base to tip; empty: none
  std::vector<double> armature;
};

struct KdlLoadResult {
  std::unique_ptr<RobotModel> model;  ///< null when errors is not empty
  ParamErrors errors;                 ///< each names `prefix` + "model", "base", "tip" or "armature"
  bool ok() const { return errors.empty(); }
};

/// Not real-time (parses a file). Fields in errors are `prefix` + model/base/tip/armature.
KdlLoadResult load_urdf(const std::string& path, const KdlLoadOptions& options, const std::string& prefix = "");
/// The same from URDF text (`origin` names it in errors).
KdlLoadResult load_urdf_string(const std::string& urdf_xml, const KdlLoadOptions& options,
                               const std::string& prefix = "", const std::string& origin = "<string>");

}  // namespace impctl::kdl
