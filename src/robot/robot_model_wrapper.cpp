#include "impctl/robot/robot_model_wrapper.hpp"

#include <stdexcept>

namespace impctl {

const RobotModel& RobotModelWrapper::non_null(const std::shared_ptr<const RobotModel>& base, const char* model) {
  if (!base) throw std::invalid_argument(std::string(model) + ": no base model");
  return *base;
}

RobotModelWrapper::RobotModelWrapper(const std::shared_ptr<const RobotModel>& base, std::vector<BodyInfo> bodies,
                                     const std::string& what)
    : RobotModel(non_null(base, "RobotModelWrapper").joints(), std::move(bodies), base->base_frame(),
                 base->tip_frame(), base->gravity_W(), base->source() + " " + what),
      base_(base) {}

std::unique_ptr<RobotWorkspace> RobotModelWrapper::make_workspace() const {
  return std::make_unique<WrapperWorkspace>(*base_);
}

void RobotModelWrapper::do_compute_kinematics(RobotData& data) const noexcept {
  RobotData& b = static_cast<WrapperWorkspace&>(*data.workspace).base;
  base_->compute_kinematics(data.q, b);
  data.X_WE = b.X_WE;
  data.J_WE = b.J_WE;
}

namespace {
// E's pose, J, V and Jdot qdot are the base's
void copy_motion(const RobotData& base, RobotData& data) noexcept {
  data.X_WE = base.X_WE;
  data.J_WE = base.J_WE;
  data.V_WE = base.V_WE;
  data.Jdot_qdot_WE = base.Jdot_qdot_WE;
}
}  // namespace

void RobotModelWrapper::do_compute_motion(RobotData& data) const noexcept {
  RobotData& b = static_cast<WrapperWorkspace&>(*data.workspace).base;
  base_->compute_motion(data.q, data.qdot, b);
  copy_motion(b, data);
}

void RobotModelWrapper::do_compute(RobotData& data) const noexcept {
  RobotData& b = static_cast<WrapperWorkspace&>(*data.workspace).base;
  base_->compute(data.q, data.qdot, b);
  copy_motion(b, data);
  add_dynamics(data);
}

}  // namespace impctl
