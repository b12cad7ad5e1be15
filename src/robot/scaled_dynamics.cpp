#include "impctl/robot/scaled_dynamics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace impctl {

namespace {
std::vector<BodyInfo> scaled_bodies(const std::shared_ptr<const RobotModel>& base, double factor) {
  std::vector<BodyInfo> bodies = RobotModelWrapper::non_null(base, "RobotWithScaledDynamics").bodies();
  if (!(std::isfinite(factor) && factor > 0.0)) {
    throw std::invalid_argument("RobotWithScaledDynamics: factor = " + std::to_string(factor) + ", must be > 0");
  }
  for (BodyInfo& b : bodies) b.mass *= factor;
  return bodies;
}
}  // namespace

struct RobotWithScaledDynamics::Workspace final : WrapperWorkspace {
  explicit Workspace(const RobotModel& base) : WrapperWorkspace(base), at_rest(base.make_data()) {}
  RobotData at_rest;  // kInertial: the base at (q, 0), whose h is gravity's
};

RobotWithScaledDynamics::RobotWithScaledDynamics(std::shared_ptr<const RobotModel> base, double factor, Terms terms)
    : RobotModelWrapper(base, scaled_bodies(base, factor),
                        terms == Terms::kAll ? "with its masses scaled" : "with its inertia scaled"),
      factor_(factor),
      terms_(terms) {}

std::unique_ptr<RobotWorkspace> RobotWithScaledDynamics::make_workspace() const {
  return std::make_unique<Workspace>(base());
}

void RobotWithScaledDynamics::add_dynamics(RobotData& data) const noexcept {
  Workspace& w = static_cast<Workspace&>(*data.workspace);
  // H_s = s H
  data.H = factor_ * w.base.H;
  if (terms_ == Terms::kAll) {
    // h_s = s h
    data.h = factor_ * w.base.h;
  } else {
    // h_s = s (h - g) + g,  g = h(q, 0)
    w.at_rest.qdot.setZero(data.q.size());
    base().compute(data.q, w.at_rest.qdot, w.at_rest);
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
