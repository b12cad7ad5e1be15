#pragma once
// The closed forms' parameters of a scenario's two-link arms (robot.* and controller_model.* of
// paper-two-link), for the tests that build a controller on the paper's arm by hand.

#include <stdexcept>

#include "impctl/sim/robot_scenario.hpp"

namespace impctl::test {

inline const PlanarTwoLinkParams& true_arm(const RobotScenario& s) {
  const PlanarTwoLinkParams* p = two_link_params(s.robot_model.get());
  if (p == nullptr) throw std::logic_error("the scenario's arm is not paper-two-link");
  return *p;
}

inline const PlanarTwoLinkParams& believed_arm(const RobotScenario& s) {
  const PlanarTwoLinkParams* p =
      two_link_params(s.controller_robot_model ? s.controller_robot_model.get() : s.robot_model.get());
  if (p == nullptr) throw std::logic_error("the scenario's belief is not paper-two-link");
  return *p;
}

}  // namespace impctl::test
