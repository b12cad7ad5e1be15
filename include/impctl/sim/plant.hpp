#pragma once
// The true robot and its environment as a simulation sees them: a plant with MuJoCo's split
// step. At each plant step the simulation first asks the plant what its state shows (sense:
// positions, velocities, the end effector's pose and the contact wrench, as mj_step1 computes
// them), may run the controller on that, and then applies a torque and lets the plant advance by
// one step (advance: as mj_step2 does). A step not preceded by sense() senses first.
//
//   builtin_plant.hpp   any RobotModel, RK4, planes of stated stiffness, damping and friction
//   adapters/mujoco     MuJoCo 2.2.2 (mj_step1 / mj_step2, Euler), a wall of known stiffness
//
// Model/Data: a Plant is constant once made and may be shared by any number of threads; each run
// owns a PlantData made by make_data() (an mjData, a RobotData and the state).

#include <Eigen/Geometry>
#include <memory>

#include "impctl/robot/joint_space.hpp"

namespace impctl {

/// What the plant shows at a state: filled by Plant::sense.
struct PlantState {
  explicit PlantState(int joints)
      : q(JointVector::Zero(joints)), qdot(JointVector::Zero(joints)), bias(JointVector::Zero(joints)) {}
  JointVector q, qdot;                                     ///< [rad, rad/s]
  Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();  ///< E's pose in W [m]
  SpatialVector V_WE = SpatialVector::Zero();              ///< [v; w] of E at its origin, in W
  JointVector bias;                                        ///< h: gravity, Coriolis, centrifugal [N m]
  /// F_int_W: the wrench the end effector exerts on the environment's surfaces, at E's origin, in
  /// W [N, N m] (the force profile the simulation adds is not in it)
  SpatialVector contact_W = SpatialVector::Zero();
  bool in_contact = false;  ///< the end effector touches a surface
  /// A plant with a wrist sensor of its own (MuJoCo's force and torque sensors): the load the
  /// tool exerts on the flange, at E's origin, in W [N, N m] (the tool's weight and inertia, and
  /// the contact through it); has_wrist_load false: the simulation models the reading itself.
  bool has_wrist_load = false;
  SpatialVector wrist_load_W = SpatialVector::Zero();
};

/// A run's state of a plant; made by Plant::make_data(), used by one thread at a time.
class PlantData {
 public:
  virtual ~PlantData() = default;
};

class Plant {
 public:
  virtual ~Plant() = default;
  virtual int joint_count() const noexcept = 0;
  /// the plant's integration step [s]
  virtual double step() const noexcept = 0;
  virtual Eigen::Vector3d gravity_W() const noexcept = 0;
  /// what integrates: "RK4 on <model>", "MuJoCo 2.2.2 (Euler)" (for reports)
  virtual const char* description() const noexcept = 0;

  virtual std::unique_ptr<PlantData> make_data() const = 0;
  /// sets the state; time restarts at 0
  virtual void reset(const JointVector& q, const JointVector& qdot, PlantData& data) const = 0;
  /// the first half of a step: what the state shows
  virtual void sense(PlantData& data, PlantState& state) const = 0;
  /// the second half: tau [N m] and an external wrench F_ext_W the end effector exerts (at E's
  /// origin, in W, beside the surfaces'), both held over one step, then the state advances
  virtual void advance(const JointVector& tau, const SpatialVector& F_ext_W, PlantData& data) const = 0;
};

}  // namespace impctl
