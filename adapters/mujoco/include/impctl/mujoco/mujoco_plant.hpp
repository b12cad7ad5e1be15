#pragma once
// MuJoCo (2.2.2) as the plant of a simulation (impctl/sim/plant.hpp): the robot's MJCF with
// torque actuators, a tool, a wrist force/torque sensor and a wall of known stiffness added, run
// by MuJoCo's split step (sense = mj_step1, advance = mj_step2).
//
// Integration: 2.2.2's split step integrates by semi-implicit Euler only (velocities first, then
// positions with the new velocities; joint damping implicit), first order where the built-in
// plant's RK4 is fourth. The step is the scenario's simulation.plant_step (1e-4 s: the wall's
// plate at K_e = 2e5 N/m rings at sqrt(K_e / m_plate) = 3.2e3 rad/s, omega h = 0.32, and the arm
// against the wall at a few hundred rad/s: omega h < 0.05; docs/plants.md).
//
// What is added to the robot's MJCF (the file itself is not changed):
//   - a motor on every hinge and slide joint, gear 1, unlimited: ctrl is tau [N m]; the MJCF's own
//     actuators are removed (impctl's controllers command torques, not MuJoCo's position servos);
//   - the joints' limits switched off and every robot geom's contacts off, as the built-in plant
//     has neither;
//   - on E (the named site) a welded body "impctl_tool": the tool's mass, centre of mass and inertia
//     (PayloadParams), the site "impctl_ft" at E with a force and a torque sensor, and a sphere of
//     radius tip_radius centred at E, the only geom that touches the wall;
//   - the wall: a plate (a box, mass plate_mass) on a slide joint along the wall's normal whose
//     joint stiffness is K_e. B_e acts on the end effector while it touches the plate, as
//     B_e (v_E . n) n (never making the wall pull), not as the plate's joint damping: 2.2.2's
//     Euler integrates joint damping implicitly (M + h D), which its constraint solver does not
//     see, and a damped 2 g plate kept a contact bias of 6 % of K_e at B_e = 2000 N s/m. Its face is tip_radius beyond the wall's plane, so
//     the sphere touches it when E reaches the plane. The sphere-plate contact is hard (solref time
//     constant 2 h, solimp 0.9999): a static press (tests/test_plants.cpp) gives force over
//     penetration equal to K_e to 1e-4 at 2e4, 1e5 and 2e5 N/m, the contact's own penetration
//     1e-7 m at 150 N. The contact is frictionless (condim 1). The wall's friction acts on the end
//     effector at E while it touches the plate, as the built-in wall's law (Wall::friction: Coulomb's,
//     regularised below friction_speed, from the plate's push and the damping), not as MuJoCo's
//     frictional contact: with condim 3 at this contact's stiffness, a tip sliding at 0.2 m/s under
//     mu = 0.01 made 2.2.2's normal force chatter (67 contact losses and a peak of 597 N on the
//     paper's task with DB-IC, against none and 475 N frictionless), with the pyramidal cone and
//     the elliptic alike, and softer time constants (4 h, 10 h), noslip iterations and impratio
//     did not cure it (docs/plants.md).
//
// Measurements: the contact force (mj_contactForce on the sphere-plate contacts, as the force the
// end effector exerts on the plate, with its moment about E) and the sensors' readings are those
// of the last mj_step2, i.e. of the state one plant step earlier (1e-4 s). The wrist load is the
// force and torque sensors' on the tool's body, which include its weight and inertia; 2.2.2
// reports the wrench the parent (the flange) exerts on the child (the tool), in the site's frame
// (measured: a tool at rest reads minus its weight, tests/test_plants.cpp), so the tool's load on
// the flange is its opposite, in W at E. An external wrench F_ext acts on the tool's body
// (xfrc_applied), so the sensor sees it as a contact through the tool.

#include <memory>
#include <string>

#include "impctl/param_error.hpp"
#include "impctl/robot/payload.hpp"
#include "impctl/robot/joint_info.hpp"
#include "impctl/sim/plant.hpp"
#include "impctl/sim/wall.hpp"

namespace impctl::mujoco {

struct MujocoPlantSpec {
  std::string mjcf_path;   ///< the robot's MJCF file, or
  std::string mjcf_text;   ///< its text (when mjcf_path is empty)
  std::string site;        ///< E
  PayloadParams tool;      ///< on E
  WallParams wall;
  double step = 1e-4;      ///< [s]
  double tip_radius = 0.005;   ///< [m]
  double plate_mass = 0.002;    ///< [kg]
};

class MujocoPlant final : public Plant {
 public:
  /// Errors name `prefix` + the field (model, site) or MuJoCo's compiler message.
  static std::unique_ptr<MujocoPlant> make(const MujocoPlantSpec& spec, ParamErrors& errors,
                                           const std::string& prefix = "plant.");
  ~MujocoPlant() override;

  int joint_count() const noexcept override;
  double step() const noexcept override;
  Eigen::Vector3d gravity_W() const noexcept override;
  const char* description() const noexcept override { return "MuJoCo 2.2.2 (split step, Euler)"; }
  std::unique_ptr<PlantData> make_data() const override;
  void reset(const JointVector& q, const JointVector& qdot, PlantData& data) const override;
  void sense(PlantData& data, PlantState& state) const override;
  void advance(const JointVector& tau, const SpatialVector& F_ext_W, PlantData& data) const override;

  /// the arm's joints as the plant has them (name, hinge: revolute, slide: prismatic), in the
  /// order of q; the wall's plate joint is not one
  const std::vector<JointInfo>& joints() const noexcept;
  /// the MJCF MuJoCo compiled (the robot's with the additions above)
  const std::string& xml() const noexcept;
  /// the wall plate's displacement into the wall [m] (tests)
  double plate_displacement(const PlantData& data) const;

  struct Impl;
  struct Data;

 private:
  explicit MujocoPlant(std::unique_ptr<Impl> impl);
  void record(PlantData& data) const;
  std::unique_ptr<Impl> impl_;
};

/// The paper's planar two-link arm (PlanarTwoLinkParams's closed forms) as an MJCF: two hinges
/// about z, the links' masses and inertias, the end load a point mass at the tip, the site "tip".
std::string planar_two_link_mjcf(double l1, double l2, double m1, double m2, double end_mass, double c1, double c2,
                                 double I1, double I2, const Eigen::Vector2d& gravity);

}  // namespace impctl::mujoco
