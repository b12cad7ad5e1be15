#include "impctl/control/owned_controller.hpp"

#include <stdexcept>
#include <utility>

namespace impctl {

namespace {
const ControllerSpec& checked(const ControllerSpec& s) {
  if (!s.belief) throw std::invalid_argument("belief: a controller needs the arm it believes in");
  if (!s.trajectory) throw std::invalid_argument("trajectory: a controller needs x_0(t)");
  return s;
}
}  // namespace

OwnedController::OwnedController(ControllerSpec spec, Method method, const VirtualTrajectory* trajectory)
    : spec_(std::move(spec)),
      pb_model_(checked(spec_).impedance, spec_.control_period, spec_.pb_scheme, spec_.axes),
      im_model_(spec_.impedance, spec_.im_step > 0.0 ? spec_.im_step : spec_.control_period, spec_.im_scheme, spec_.axes),
      pb_loop_(spec_.pb_loop),
      im_loop_(spec_.im_loop) {
  method_ = make_method(method, {*spec_.belief, spec_.axes, pb_model_, im_model_, trajectory ? *trajectory : *spec_.trajectory,
                                 pb_loop_, im_loop_, spec_.jacobian_damping, spec_.null_space, spec_.ik});
  if (spec_.guard) {
    GuardParams g = *spec_.guard;
    g.control_period = spec_.control_period;
    guard_ = std::make_unique<GuardedController>(*method_, g);
  }
}

}  // namespace impctl
