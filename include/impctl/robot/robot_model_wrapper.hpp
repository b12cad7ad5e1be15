#pragma once
// A robot model made from another (its base) by changing its dynamics only: a tool on the
// flange (payload.hpp), the masses believed scaled (scaled_dynamics.hpp). The kinematics are the
// base's, forwarded here once:
//
//   compute_kinematics: X_WE, J_WE                    the base's
//   compute_motion:     X_WE, J_WE, V_WE, Jdot_qdot_WE the base's
//   compute:            the base's, then H and h from add_dynamics(base's data)
//
// A derived model gives add_dynamics and, if it needs more scratch data than the base's own
// RobotData, a workspace derived from WrapperWorkspace. Real-time safe as the base is: each
// compute calls the base's on the workspace's data, made once with the model's data.

#include <memory>
#include <string>
#include <vector>

#include "impctl/robot/robot_model.hpp"

namespace impctl {

class RobotModelWrapper : public RobotModel {
 public:
  const RobotModel& base() const noexcept { return *base_; }

  /// *base, or std::invalid_argument naming `model` when it is null (a derived model's check,
  /// made before its parameters are read from the base)
  static const RobotModel& non_null(const std::shared_ptr<const RobotModel>& base, const char* model);

 protected:
  /// The scratch data of a compute: the base's at the same (q, qdot).
  struct WrapperWorkspace : RobotWorkspace {
    explicit WrapperWorkspace(const RobotModel& base) : base(base.make_data()) {}
    RobotData base;
  };

  /// `base` non-null (else std::invalid_argument naming `what`); the model has the base's
  /// joints, frames and gravity, these `bodies`, and the source "<base's source> <what>".
  RobotModelWrapper(const std::shared_ptr<const RobotModel>& base, std::vector<BodyInfo> bodies,
                    const std::string& what);

  /// the base's data at the model's (q, qdot), computed whole
  static const RobotData& base_data(const RobotData& data) noexcept {
    return static_cast<const WrapperWorkspace&>(*data.workspace).base;
  }
  /// H and h of the model, from the base's data (base_data(data)) and the workspace
  virtual void add_dynamics(RobotData& data) const noexcept = 0;
  std::unique_ptr<RobotWorkspace> make_workspace() const override;

 private:
  void do_compute_kinematics(RobotData& data) const noexcept final;
  void do_compute_motion(RobotData& data) const noexcept final;
  void do_compute(RobotData& data) const noexcept final;

  std::shared_ptr<const RobotModel> base_;
};

}  // namespace impctl
