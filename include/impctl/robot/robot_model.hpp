#pragma once
// A serial robot's kinematics and dynamics, its joint count known at run time.
//
// Implementations: the paper's planar two-link arm in closed form (planar_two_link_model.hpp),
// any URDF chain through Orocos KDL (adapters/kdl) and any MJCF through MuJoCo (adapters/mujoco).
// docs/robots.md says how to add one.
//
// compute(q, qdot, data) fills every term of RobotData in one pass, so that a control cycle
// computes each term once and every consumer (the impedance law, the inner loop, the guard)
// reads the same numbers. compute_kinematics(q, data) fills the pose and the Jacobian only (the
// iterations of an inverse kinematics); compute_motion(q, qdot, data) the pose, J, V and
// Jdot qdot without H and h (a joint reference's feed-forward, joint_reference.hpp). Both are const, noexcept and allocate nothing: the
// real-time path. A RobotModel is immutable once made; share it, give each user its own data.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "impctl/robot/joint_info.hpp"
#include "impctl/robot/robot_data.hpp"

namespace impctl {

class RobotModel {
 public:
  virtual ~RobotModel() = default;

  /// n, at most kMaxJoints
  int joint_count() const noexcept { return static_cast<int>(joints_.size()); }
  const std::vector<JointInfo>& joints() const noexcept { return joints_; }
  /// the moving bodies, base to tip
  const std::vector<BodyInfo>& bodies() const noexcept { return bodies_; }
  const std::string& base_frame() const noexcept { return base_frame_; }  ///< W
  const std::string& tip_frame() const noexcept { return tip_frame_; }    ///< E
  /// gravity's acceleration in W [m/s^2], as h includes it
  const Eigen::Vector3d& gravity_W() const noexcept { return gravity_W_; }
  /// where the model came from: "analytic planar two-link", a file's path
  const std::string& source() const noexcept { return source_; }

  /// A data sized for this model. Not real-time: call it once per user.
  RobotData make_data() const {
    RobotData d(joint_count());
    d.workspace = make_workspace();
    return d;
  }

  /// X_WE and J_WE at q. Preconditions: data from make_data(); q.size() == n.
  void compute_kinematics(const JointVector& q, RobotData& data) const noexcept {
    data.q = q;
    data.dynamics_valid = false;
    do_compute_kinematics(data);
  }

  /// X_WE, J_WE, V_WE and Jdot_qdot_WE at (q, qdot); H and h are left as they were. Preconditions
  /// as compute_kinematics.
  void compute_motion(const JointVector& q, const JointVector& qdot, RobotData& data) const noexcept {
    data.q = q;
    data.qdot = qdot;
    data.dynamics_valid = false;
    do_compute_motion(data);
  }

  /// Every term of RobotData at (q, qdot). Preconditions as compute_kinematics.
  void compute(const JointVector& q, const JointVector& qdot, RobotData& data) const noexcept {
    data.q = q;
    data.qdot = qdot;
    do_compute(data);
    data.dynamics_valid = true;
  }

 protected:
  RobotModel(std::vector<JointInfo> joints, std::vector<BodyInfo> bodies, std::string base_frame,
             std::string tip_frame, const Eigen::Vector3d& gravity_W, std::string source)
      : joints_(std::move(joints)),
        bodies_(std::move(bodies)),
        base_frame_(std::move(base_frame)),
        tip_frame_(std::move(tip_frame)),
        gravity_W_(gravity_W),
        source_(std::move(source)) {}

  /// Fill X_WE and J_WE from data.q.
  virtual void do_compute_kinematics(RobotData& data) const noexcept = 0;
  /// Fill every term from data.q and data.qdot.
  virtual void do_compute(RobotData& data) const noexcept = 0;
  /// Fill X_WE, J_WE, V_WE and Jdot_qdot_WE from data.q and data.qdot (by default: every term).
  virtual void do_compute_motion(RobotData& data) const noexcept { do_compute(data); }
  virtual std::unique_ptr<RobotWorkspace> make_workspace() const { return nullptr; }

 private:
  std::vector<JointInfo> joints_;
  std::vector<BodyInfo> bodies_;
  std::string base_frame_;
  std::string tip_frame_;
  Eigen::Vector3d gravity_W_;
  std::string source_;
};

}  // namespace impctl
