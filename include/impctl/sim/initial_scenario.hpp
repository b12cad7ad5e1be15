#pragma once
// A first scenario for an arm impctl has not seen: what `impctl init MODEL` writes. Each choice
// is a stated rule, so that the user can see why a number is what it is and change it:
//
// - the start pose: the file's own named pose (an MJCF keyframe "home", else its first) where
//   it has one; otherwise the most manipulable of `candidates` seeded poses near mid-range:
//   each joint within the middle half of its range, at most +-pi/2 about its middle, the end
//   effector at least `min_reach` from the base's z axis and above the base, scored by the
//   smallest singular value of J_task (its rotational rows times kRotationLength, so that a
//   6-D task weighs turning and moving alike). The pose must also carry the whole task: every
//   point of x_0's path (the approach, the depth, the slide) is reached from it by the inverse
//   kinematics within the joints' ranges, at a smallest singular value at least half the
//   start's; the best-scored pose that does is chosen.
// - the wall: `wall_distance` in front of the end effector along `approach_W` (default: the
//   horizontal direction from the base's z axis out to the end effector), its normal that
//   direction; x_0 goes `depth` beyond it and slides `slide_length` along s = z x n (x x n if n
//   is vertical).
// - the impedance: M the largest principal value of the arm's task-space inertia Lambda at the
//   start (its translational and rotational blocks each), rounded up to two significant
//   figures, so that DB-IC has no inertia to add; K = M w^2, B = 2 zeta M w.
// - the inner loop of PB-IC and IM-IC: P = (r w)^2, D = 2 r w per unit inertia (critically
//   damped), r = `inner_loop_ratio`.
// Not real-time (searches poses, runs inverse kinematics).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "impctl/param_error.hpp"
#include "impctl/robot/named_pose.hpp"
#include "impctl/robot/robot_model.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

struct InitialScenarioRequest {
  std::shared_ptr<const RobotModel> robot;
  TaskAxes axes = TaskAxes::all();
  std::vector<NamedPose> poses;                  ///< the file's named poses (MJCF keyframes)
  std::optional<Eigen::Vector3d> approach_W;     ///< unit, from E towards the wall; empty: the rule above
  double wall_distance = 0.03;                   ///< [m]
  double depth = 0.01;                           ///< [m] x_0 beyond the wall
  double slide_length = 0.1;                     ///< [m]
  double natural_frequency = 20.0;               ///< w [rad/s] of the desired impedance
  double damping_ratio = 1.0;                    ///< zeta
  double inner_loop_ratio = 1.5;                 ///< r: the inner loop's frequency over w
  double min_reach = 0.25;                       ///< [m] of the end effector from the base's z axis
  int candidates = 2000;                         ///< poses tried by the rule
  unsigned seed = 1;

  /// every problem, named by the command line's options (prefix + "wall-distance", ...)
  ParamErrors validate(const std::string& prefix) const;
};

/// [m] the length a rotational row of J_task is scaled by in the start pose's score
inline constexpr double kRotationLength = 0.5;

struct InitialScenario {
  JointVector q_start;                 ///< [rad or m]
  std::string start_rule;              ///< how q_start was chosen, one sentence
  double sigma_min = 0.0;              ///< J_task's smallest singular value at q_start (scaled) [m]
  double sigma_max = 0.0;              ///< its largest [m]
  Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();
  Eigen::Vector3d approach_W = Eigen::Vector3d::UnitX();  ///< the wall's normal
  Eigen::Vector3d wall_point_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d slide_W = Eigen::Vector3d::UnitY();
  double mass_translation = 0.0;       ///< M [kg]
  double mass_rotation = 0.0;          ///< [kg m^2]; 0 for a translational task
  double lambda_translation = 0.0;     ///< Lambda's largest principal value, translational block [kg]
  double lambda_rotation = 0.0;        ///< rotational block [kg m^2]
  double inner_loop_frequency = 0.0;   ///< r w [rad/s]
  bool redundant = false;              ///< more joints than task coordinates
};

/// The rules above. Errors name the request's fields by the command line's options (prefix +
/// "wall-axis", ...), and "model" when no pose of the model carries the task.
std::optional<InitialScenario> make_initial_scenario(const InitialScenarioRequest& request, ParamErrors& errors,
                                                     const std::string& prefix);

}  // namespace impctl
