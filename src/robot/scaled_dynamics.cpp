#include "impctl/robot/scaled_dynamics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace impctl {

namespace {
const RobotModel& checked(const std::shared_ptr<const RobotModel>& base, double factor) {
  if (!base) throw std::invalid_argument("RobotWithScaledDynamics: no base model");
  if (!(std::isfinite(factor) && factor > 0.0)) {
    throw std::invalid_argument("RobotWithScaledDynamics: factor = " + std::to_string(factor) + ", must be > 0");
  }
  return *base;
}
std::vector<BodyInfo> scaled_bodies(std::vector<BodyInfo> bodies, double factor) {
  for (BodyInfo& b : bodies) b.mass *= factor;
  return bodies;
}
void copy_motion(const RobotData& base, RobotData& data) noexcept {
  data.X_WE = base.X_WE;
  data.J_WE = base.J_WE;
  data.V_WE = base.V_WE;
  data.Jdot_qdot_WE = base.Jdot_qdot_WE;
}
}  // namespace

struct RobotWithScaledDynamics::Workspace final : RobotWorkspace {
  explicit Workspace(const RobotModel& base) : base(base.make_data()), at_rest(base.make_data()) {}
  RobotData base;
  RobotData at_rest;  // kInertial: the base at (q, 0), whose h is gravity's
};

RobotWithScaledDynamics::RobotWithScaledDynamics(std::shared_ptr<const RobotModel> base, double factor, Terms terms)
    : RobotModel(checked(base, factor).joints(), scaled_bodies(base->bodies(), factor), base->base_frame(),
                 base->tip_frame(), base->gravity_W(),
                 base->source() + (terms == Terms::kAll ? " with its masses scaled" : " with its inertia scaled")),
      base_(std::move(base)),
      factor_(factor),
      terms_(terms) {}

std::unique_ptr<RobotWorkspace> RobotWithScaledDynamics::make_workspace() const {
  return std::make_unique<Workspace>(*base_);
}

void RobotWithScaledDynamics::do_compute_kinematics(RobotData& data) const noexcept {
  RobotData& b = static_cast<Workspace&>(*data.workspace).base;
  base_->compute_kinematics(data.q, b);
  data.X_WE = b.X_WE;
  data.J_WE = b.J_WE;
}

void RobotWithScaledDynamics::do_compute_motion(RobotData& data) const noexcept {
  RobotData& b = static_cast<Workspace&>(*data.workspace).base;
  base_->compute_motion(data.q, data.qdot, b);
  copy_motion(b, data);
}

void RobotWithScaledDynamics::do_compute(RobotData& data) const noexcept {
  Workspace& w = static_cast<Workspace&>(*data.workspace);
  base_->compute(data.q, data.qdot, w.base);
  copy_motion(w.base, data);
  // H_s = s H
  data.H = factor_ * w.base.H;
  if (terms_ == Terms::kAll) {
    // h_s = s h
    data.h = factor_ * w.base.h;
  } else {
    // h_s = s (h - g) + g,  g = h(q, 0)
    w.at_rest.qdot.setZero(data.q.size());
    base_->compute(data.q, w.at_rest.qdot, w.at_rest);
    data.h = factor_ * w.base.h + (1.0 - factor_) * w.at_rest.h;
  }
}

std::shared_ptr<const RobotModel> with_scaled_dynamics(std::shared_ptr<const RobotModel> arm, double mass_scale,
                                                       double inertia_scale) {
  if (mass_scale != 1.0) arm = std::make_shared<const RobotWithScaledDynamics>(std::move(arm), mass_scale);
  if (inertia_scale != 1.0) {
    arm = std::make_shared<const RobotWithScaledDynamics>(std::move(arm), inertia_scale,
                                                          RobotWithScaledDynamics::Terms::kInertial);
  }
  return arm;
}

}  // namespace impctl
