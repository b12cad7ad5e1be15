#pragma once
// The paper's planar two-link arm (Sec. 5.1, Eq. 25) as a RobotModel: the closed forms of
// planar_two_link.hpp in the run-time-sized Model/Data interface, the reference that the KDL and
// MuJoCo models of models/two_link.urdf and models/two_link.xml are checked against.
//
// W is the base frame: the arm moves in W's x-y plane, both joints turn about W's z axis. E is
// the tip, its x axis along link 2: p_WE = (x, y, 0), R_WE = Rz(q1 + q2). Gravity lies in the
// plane (params.gravity), or is zero (the paper's horizontal arm); a gravity along z would act
// on the bearings only.

#include "impctl/robot/planar_two_link.hpp"
#include "impctl/robot/robot_model.hpp"

namespace impctl {

class PlanarTwoLinkModel final : public RobotModel {
 public:
  /// Precondition: params.validate() is empty.
  explicit PlanarTwoLinkModel(const PlanarTwoLinkParams& params);

  const PlanarTwoLink& closed_form() const noexcept { return arm_; }

 protected:
  void do_compute_kinematics(RobotData& data) const noexcept override;
  void do_compute(RobotData& data) const noexcept override;
  void do_compute_motion(RobotData& data) const noexcept override;

 private:
  PlanarTwoLink arm_;
};

}  // namespace impctl
