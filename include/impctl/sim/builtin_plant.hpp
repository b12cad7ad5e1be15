#pragma once
// The built-in plant (plant.hpp): any RobotModel integrated by classical RK4 with a fixed step,
// the torque and the external wrench held over the step, against a wall (wall.hpp: a plane of
// stated stiffness K_e and damping B_e, and Coulomb friction mu along it):
//
//   H(q) qddot + h(q, qdot) = tau - J_WE^T (F_wall(p_WE, v_WE) + F_ext)      (Eq. 1)
//
// F_wall acts at E's origin (a point contact: no moment). The state's kinematics computed by
// sense() are reused by the next step's first RK4 stage (the same numbers, one compute fewer).

#include <memory>

#include "impctl/robot/robot_model.hpp"
#include "impctl/sim/plant.hpp"
#include "impctl/sim/wall.hpp"

namespace impctl {

class BuiltinPlant final : public Plant {
 public:
  /// `robot` must outlive the plant; `step` > 0 [s].
  BuiltinPlant(const RobotModel& robot, const WallParams& wall, double step);

  int joint_count() const noexcept override { return robot_.joint_count(); }
  double step() const noexcept override { return step_; }
  Eigen::Vector3d gravity_W() const noexcept override { return robot_.gravity_W(); }
  const char* description() const noexcept override { return "built-in (RK4)"; }
  const Wall& wall() const noexcept { return wall_; }

  std::unique_ptr<PlantData> make_data() const override;
  void reset(const JointVector& q, const JointVector& qdot, PlantData& data) const override;
  void sense(PlantData& data, PlantState& state) const override;
  void advance(const JointVector& tau, const SpatialVector& F_ext_W, PlantData& data) const override;

 private:
  struct Data;
  const RobotModel& robot_;
  Wall wall_;
  double step_;
};

}  // namespace impctl
