#pragma once
// An MJCF robot as a RobotModel, through MuJoCo (2.2.2, Debian's libmujoco-dev).
//
// Every hinge and slide joint of the model is a joint of the robot, in the model's order; W is
// MuJoCo's world frame, E the named site. The terms:
//   X_WE       site_xpos, site_xmat after mj_kinematics
//   J_WE       mj_jacSite (rows 0-2 jacp, 3-5 jacr)
//   H          mj_crb, mj_fullM (with the joints' armature, as MuJoCo integrates it)
//   h          qfrc_bias: mj_rne with zero acceleration (Coriolis, centrifugal, gravity)
//   Jdot qdot  derived here, since 2.2.2 has no mj_jacDot: for joint i with world axis z_i and
//              anchor a_i on body b_i, whose angular velocity is w_b,
//                hinge:  d/dt [z_i x (p_E - a_i); z_i] = [zdot_i x (p_E - a_i) + z_i x (v_E - v_ai); zdot_i]
//                slide:  d/dt [z_i; 0]                 = [zdot_i; 0]
//              with zdot_i = w_b x z_i and v_ai the velocity of a_i on b_i (mj_jac at a_i);
//              Jdot qdot = sum_i (d/dt J_i) qdot_i. Checked against finite differences and KDL.
// Joint damping, stiffness and friction (qfrc_passive) are not in h.
//
// The model may have no free or ball joints (impctl's robots are serial chains of hinges and
// slides), at most kMaxJoints joints, and the site must exist.
//
// A file in MuJoCo Menagerie's layout is read as it comes (mjcf_compat.hpp): an integrator
// keyword newer than 2.2.2 and missing visual-only meshes are left out, each with a note; a
// missing mesh that defines a body's mass is an error naming the file. Its keyframes are kept as
// named poses (`poses`), for `impctl init` to start from the file's own "home".

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "impctl/param_error.hpp"
#include "impctl/robot/named_pose.hpp"
#include "impctl/robot/robot_model.hpp"

namespace impctl::mujoco {

struct MujocoLoadOptions {
  std::string site;  ///< required: the end effector E
  /// [m/s^2] in W; default: the MJCF's <option gravity> (MuJoCo's default (0, 0, -9.81))
  std::optional<Eigen::Vector3d> gravity_W;
};

struct MujocoLoadResult {
  std::unique_ptr<RobotModel> model;  ///< null when errors is not empty
  ParamErrors errors;                 ///< each names `prefix` + "model" or "site"
  std::vector<std::string> notes;     ///< what was left out of the file to read it (also printed to stderr)
  std::vector<NamedPose> poses;       ///< the file's keyframes (<key name qpos>), the robot's joints only
  bool ok() const { return errors.empty(); }
};

/// Not real-time (compiles the MJCF).
MujocoLoadResult load_mjcf(const std::string& path, const MujocoLoadOptions& options, const std::string& prefix = "");

}  // namespace impctl::mujoco
