// bench/planar_db_ic_floor.hpp, the hand-written DB-IC that make bench measures impctl's against,
// computes the same law: on every recorded input of a closed-loop run of the paper's task, its
// torque is impctl's DynamicsBasedController's with the same arm, impedance and held x_0 (away
// from singular poses, where impctl's damped inverse is the exact one).
#include <gtest/gtest.h>

#include "../bench/planar_db_ic_floor.hpp"
#include "impctl/control/db_ic.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "two_link_arms.hpp"

namespace impctl {
namespace {

TEST(BenchFloor, TheHandWrittenDbIcIsImpctlsLaw) {
  RobotScenario s = RobotScenario::paper_nominal();
  s.simulation.duration = 2.0;
  const SimulationResult run = run_robot_scenario(s, Method::kDynamicsBased);
  ASSERT_GT(run.samples.size(), 1000u);

  const PlanarTwoLinkModel arm(test::believed_arm(s));
  const TaskAxes axes = TaskAxes::planar_xy();
  const Eigen::Vector2d x0(0.55, 0.1);
  const ImpedanceModel impedance(s.impedance, s.simulation.control_period, IntegrationScheme::kExact);
  const ConstantTrajectory hold{TaskVector(x0)};
  const DynamicsBasedController db(arm, axes, impedance, hold);
  const bench::PlanarDbIcFloor floor(test::believed_arm(s), s.impedance.mass, s.impedance.damping, s.impedance.stiffness,
                                     x0);
  ControllerData data = db.make_data();
  ControllerOutput out = db.make_output();
  {
    ControllerInput start(2, 2);
    start.q = run.samples.front().q;
    start.qdot = run.samples.front().qdot;
    db.reset(start, data);  // DB-IC keeps no state; reset activates it
  }
  int in_contact = 0;
  for (const auto& x : run.samples) {
    ControllerInput in(2, 2);
    in.q = x.q;
    in.qdot = x.qdot;
    in.F_int_W = x.force_measured;
    in.t = x.t;
    db.update(in, data, out);
    ASSERT_EQ(out.jacobian.status, JacobianStatus::kRegular) << "at t = " << x.t;
    const Eigen::Vector2d tau = floor.torque(x.q.head<2>(), x.qdot.head<2>(), x.force_measured.head<2>());
    // the same arithmetic up to rounding (the sum formulas for q1 + q2, the adjugate inverse)
    ASSERT_NEAR(tau(0), out.tau(0), 1e-9 * (1.0 + std::abs(out.tau(0)))) << "at t = " << x.t;
    ASSERT_NEAR(tau(1), out.tau(1), 1e-9 * (1.0 + std::abs(out.tau(1)))) << "at t = " << x.t;
    in_contact += x.in_contact ? 1 : 0;
  }
  EXPECT_GT(in_contact, 100);  // the inputs include contact forces, not only free motion
}

}  // namespace
}  // namespace impctl
