#pragma once
// The ideal impedance of a contact run (the "model trajectory" of Fig. 5): the desired impedance
// itself, in contact with the same wall and driven by the same x_0(t), against which a run's
// impedance error is measured. Simulation integrates it beside the robot; a caller that writes its
// own loop (the Python building blocks, examples/python_loop.py) integrates it the same way.
//
//   M xddot = K (x_0 (-) x) + B (xdot_0 - xdot) - F_wall(x, xdot) - F_ext(t)
//
// by RK4 with the step h (the plant's), x_0 and F_ext held over the step, in the chart at x
// (x (+) z, z = 0 at the step's start; x + z for a translational task). The reference moves in
// the task's coordinates; its position in W, where the wall acts on it, is the end effector's
// rest position with the task's coordinates replaced (the other coordinates held).
//
// Model/State: an IdealImpedance is constant once made; a run's state is an IdealImpedanceState.

#include <Eigen/Geometry>
#include <vector>

#include "impctl/control/impedance_model.hpp"
#include "impctl/control/virtual_trajectory.hpp"
#include "impctl/robot/task_axes.hpp"
#include "impctl/sim/force_profile.hpp"
#include "impctl/sim/run_metrics.hpp"
#include "impctl/sim/wall.hpp"

namespace impctl {

struct IdealImpedanceState {
  TaskVector x, xdot;                                  ///< [m, m/s] (rotational: rad, rad/s)
  Eigen::Vector3d p_rest_WE = Eigen::Vector3d::Zero();  ///< the start position: the other coordinates [m]
};

class IdealImpedance {
 public:
  /// All references must outlive the reference. Throws std::invalid_argument as ImpedanceModel
  /// does (impedance invalid for axes, step not positive).
  IdealImpedance(const TaskAxes& axes, const Wall& wall, const ImpedanceParams& impedance,
                 const VirtualTrajectory& trajectory, double step);

  /// F_ext(t) beside the wall's (task coordinates; nullptr: none); must outlive the reference.
  void set_force_profile(const ForceProfile* profile) noexcept { profile_ = profile; }

  /// At rest at the end effector's start pose X_WE.
  IdealImpedanceState start(const Eigen::Isometry3d& X_WE) const;
  /// One step of h from t.
  void step(IdealImpedanceState& s, double t) const noexcept;

  /// F_int at t: the wall's force on the reference plus F_ext(t) [N]
  TaskVector force(const IdealImpedanceState& s, double t) const noexcept;
  /// the wall's force alone at (x, xdot) [N]
  TaskVector wall_force(const TaskVector& x, const TaskVector& xdot, const Eigen::Vector3d& p_rest_WE) const noexcept;
  /// F_ext(t) [N] (zero without a profile)
  TaskVector external(double t) const noexcept;
  /// the reference penetrates the wall
  bool in_contact(const IdealImpedanceState& s) const noexcept;
  /// x_0(t)'s depth beyond the wall: its position's penetration (Wall::penetration) [m]
  double x0_depth(double t, const Eigen::Vector3d& p_rest_WE) const noexcept;
  /// x_0(t) is inside the wall: x0_depth > 0
  bool x0_inside(double t, const Eigen::Vector3d& p_rest_WE) const noexcept { return x0_depth(t, p_rest_WE) > 0.0; }
  /// The inside phases of x_0 and their holds (run_metrics.hpp) over `samples` control instants
  /// k dt (x_0 depends on time alone: known before a run; RunMetricsAccumulator needs them).
  std::vector<InsidePhase> inside_phases(const Eigen::Vector3d& p_rest_WE, double control_period, long samples) const;

  double step_size() const noexcept { return impedance_.step(); }
  const TaskAxes& axes() const noexcept { return axes_; }

 private:
  TaskAxes axes_;
  const Wall& wall_;
  ImpedanceModel impedance_;
  const VirtualTrajectory& trajectory_;
  const ForceProfile* profile_ = nullptr;
};

}  // namespace impctl
