#include "impctl/sim/builtin_plant.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

namespace impctl {

struct BuiltinPlant::Data final : PlantData {
  explicit Data(const RobotModel& robot)
      : robot(robot.make_data()), ldlt(robot.joint_count()), q(JointVector::Zero(robot.joint_count())),
        qdot(JointVector::Zero(robot.joint_count())) {}
  RobotData robot;  // the terms at the state last computed
  Eigen::LDLT<JointMatrix> ldlt;  // H's factors, reused (no copy of a fresh one per stage)
  JointVector q, qdot;
  bool sensed = false;  // robot holds the terms at (q, qdot)
};

BuiltinPlant::BuiltinPlant(const RobotModel& robot, const WallParams& wall, double step)
    : robot_(robot), wall_(wall), step_(step) {
  if (!(step > 0.0)) throw std::invalid_argument("BuiltinPlant: the step must be positive");
}

std::unique_ptr<PlantData> BuiltinPlant::make_data() const { return std::make_unique<Data>(robot_); }

void BuiltinPlant::reset(const JointVector& q, const JointVector& qdot, PlantData& data) const {
  auto& d = static_cast<Data&>(data);
  d.q = q;
  d.qdot = qdot;
  d.sensed = false;
}

void BuiltinPlant::sense(PlantData& data, PlantState& state) const {
  auto& d = static_cast<Data&>(data);
  robot_.compute(d.q, d.qdot, d.robot);
  d.sensed = true;
  state.q = d.q;
  state.qdot = d.qdot;
  state.X_WE = d.robot.X_WE;
  state.V_WE = d.robot.V_WE;
  state.bias = d.robot.h;
  const Eigen::Vector3d p_WE = d.robot.X_WE.translation();
  state.contact_W.setZero();
  state.contact_W.head<3>() = wall_.force(p_WE, d.robot.V_WE.head<3>());
  state.in_contact = wall_.in_contact(p_WE);
  state.has_wrist_load = false;
}

void BuiltinPlant::advance(const JointVector& tau, const SpatialVector& F_ext_W, PlantData& data) const {
  auto& d = static_cast<Data&>(data);
  // qddot = H^-1 [tau - h - J_WE^T (F_wall + F_ext)]            (Eq. 1, F_int on the environment)
  const auto acceleration = [&](const JointVector& q, const JointVector& qdot, bool computed) {
    if (!computed) robot_.compute(q, qdot, d.robot);
    SpatialVector f = F_ext_W;
    f.head<3>() += wall_.force(d.robot.X_WE.translation(), d.robot.V_WE.head<3>());
    d.ldlt.compute(d.robot.H);
    return JointVector(d.ldlt.solve(tau - d.robot.h - d.robot.J_WE.transpose() * f));
  };
  // classical RK4, torque and external wrench held
  const double h = step_;
  const JointVector& q = d.q;
  const JointVector& qdot = d.qdot;
  const JointVector a1 = acceleration(q, qdot, d.sensed);
  const JointVector q2 = q + 0.5 * h * qdot, v2 = qdot + 0.5 * h * a1;
  const JointVector a2 = acceleration(q2, v2, false);
  const JointVector q3 = q + 0.5 * h * v2, v3 = qdot + 0.5 * h * a2;
  const JointVector a3 = acceleration(q3, v3, false);
  const JointVector q4 = q + h * v3, v4 = qdot + h * a3;
  const JointVector a4 = acceleration(q4, v4, false);
  d.q += h / 6.0 * (qdot + 2.0 * v2 + 2.0 * v3 + v4);
  d.qdot += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  d.sensed = false;
}

}  // namespace impctl
