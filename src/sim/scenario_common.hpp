#pragma once
// What both kinds of scenario do alike (internal to src/sim), from the members both scenario
// types name the same: the checks of the parts they share, and what they give their controllers
// (the impedance, the control period, the schemes, the inner loops, the Jacobian's damping).

#include "impctl/control/owned_controller.hpp"
#include "impctl/param_error.hpp"

namespace impctl::detail {

template <class Scenario>
ControllerSpec controller_spec_of(const Scenario& s) {
  ControllerSpec c;
  c.impedance = s.impedance;
  c.control_period = s.simulation.control_period;
  c.pb_scheme = s.pb_scheme;
  c.im_step = s.im_step;
  c.im_scheme = s.im_scheme;
  c.pb_loop = s.pb_loop;
  c.im_loop = s.im_loop;
  c.jacobian_damping = s.jacobian_damping;
  return c;
}

/// The shared parts' problems, each naming its key: the tools and the belief's scaling, the
/// wall, the sensor, the simulation, the loops (n joints), IM-IC's step, the Jacobian's damping,
/// the guard (n joints; its control_period is the simulation's, checked there) and the injected
/// fault (m task coordinates).
template <class Scenario>
void validate_shared(const Scenario& s, int n, int m, ParamErrors& errors) {
  const auto add = [&](ParamErrors more) { errors.insert(errors.end(), more.begin(), more.end()); };
  add(s.tool.validate("tool."));
  add(s.controller_tool.validate("controller_tool."));
  {
    ParamChecker check(errors);
    check.positive("controller_model.mass_scale", s.controller_mass_scale);
    check.positive("controller_model.inertia_scale", s.controller_inertia_scale);
  }
  add(s.wall.validate("wall."));
  add(s.sensor.validate("sensor."));
  add(s.simulation.validate("simulation."));
  add(s.pb_loop.validate("pb.", n));
  add(s.im_loop.validate("im.", n));
  {
    ParamChecker check(errors);
    check.nonnegative("im.integration_step", s.im_step, "s");
    if (!s.sensor_offset.allFinite()) check.fail("sensor.offset", "(vector)", "must be finite [N, N m]");
  }
  add(s.jacobian_damping.validate("controllers."));
  add(s.guard.validate("guard.", n));
  add(s.fault.validate("fault.", m));
}

}  // namespace impctl::detail
