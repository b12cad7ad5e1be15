#pragma once
// A two-joint RobotModel (a URDF through KDL, an MJCF through MuJoCo, the closed forms) seen
// through the planar task's coordinates x and y of p_WE, as the compile-time-sized interface
// FixedRobotModel<2, 2> that today's controllers and simulation take.
//
//   L(q) = S p_WE,  J = S J_WE,  Jdot qdot = S Jdot_qdot_WE,  H, h as computed,   S = rows x, y
//
// A bridge: it lets the paper's task run on a robot model from a file while the controllers still
// have fixed sizes (docs/robots.md). It keeps one RobotData, reused while q (and qdot) repeat bit
// for bit, so one object must not be shared between threads; each controller and plant gets its
// own. The inverse kinematics is damped least squares from the seed, to 1e-12 m.

#include <memory>

#include "impctl/robot/fixed_robot_model.hpp"
#include "impctl/robot/robot_model.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

class PlanarTaskView final : public FixedRobotModel<2, 2> {
 public:
  /// Precondition: model->joint_count() == 2.
  explicit PlanarTaskView(std::shared_ptr<const RobotModel> model)
      : model_(std::move(model)), data_(model_->make_data()) {}

  const RobotModel& model() const noexcept { return *model_; }

  TaskVector forward_kinematics(const JointVector& q) const noexcept override {
    kinematics(q);
    return data_.X_WE.translation().head<2>();
  }
  Jacobian jacobian(const JointVector& q) const noexcept override {
    kinematics(q);
    return data_.J_WE.topRows<2>();
  }
  TaskVector jacobian_dot_qdot(const JointVector& q, const JointVector& qdot) const noexcept override {
    dynamics(q, qdot);
    return data_.Jdot_qdot_WE.head<2>();
  }
  JointMatrix inertia(const JointVector& q) const noexcept override {
    // H depends on q only: any computed qdot will do
    if (!(data_.dynamics_valid && same(data_.q, q))) dynamics(q, JointVector::Zero());
    return data_.H;
  }
  JointVector bias(const JointVector& q, const JointVector& qdot) const noexcept override {
    dynamics(q, qdot);
    return data_.h;
  }
  IkResult<2> inverse_kinematics(const TaskVector& x, const JointVector& seed) const noexcept override {
    DlsSettings s;
    s.tolerance = 1e-12;
    return inverse_kinematics_dls(x, seed, s);
  }

 private:
  static bool same(const impctl::JointVector& a, const JointVector& b) noexcept { return a(0) == b(0) && a(1) == b(1); }
  void kinematics(const JointVector& q) const noexcept {
    if (!(computed_ && same(data_.q, q))) {
      model_->compute_kinematics(q, data_);
      computed_ = true;
    }
  }
  void dynamics(const JointVector& q, const JointVector& qdot) const noexcept {
    if (!(data_.dynamics_valid && same(data_.q, q) && same(data_.qdot, qdot))) {
      model_->compute(q, qdot, data_);
      computed_ = true;
    }
  }

  std::shared_ptr<const RobotModel> model_;
  mutable RobotData data_;
  mutable bool computed_ = false;  ///< data_ holds some q's pose and J
};

}  // namespace impctl
