#include "impctl/robot/payload.hpp"

#include <Eigen/Eigenvalues>
#include <stdexcept>

#include "impctl/robot/so3.hpp"

namespace impctl {

ParamErrors PayloadParams::validate(const std::string& prefix) const {
  ParamErrors errors;
  ParamChecker check(errors);
  check.nonnegative(prefix + "mass", mass, "kg");
  if (!com_E.allFinite()) check.fail(prefix + "com", "a non-finite vector", "must be three finite numbers [m]");
  const bool symmetric = inertia_E.allFinite() && (inertia_E - inertia_E.transpose()).norm() <= 1e-12 * (1.0 + inertia_E.norm());
  if (!symmetric) {
    check.fail(prefix + "inertia", "a matrix that is not symmetric and finite", "must be symmetric [kg m^2]");
  } else if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia_E, Eigen::EigenvaluesOnly).eigenvalues()(0) <
             -1e-12 * (1.0 + inertia_E.norm())) {
    check.fail(prefix + "inertia", "a matrix with a negative eigenvalue", "must be positive semi-definite [kg m^2]");
  }
  return errors;
}

namespace {
std::vector<BodyInfo> with_tool(const std::shared_ptr<const RobotModel>& base, const PayloadParams& p) {
  std::vector<BodyInfo> bodies = RobotModelWrapper::non_null(base, "RobotWithPayload").bodies();
  if (const ParamErrors e = p.validate("payload."); !e.empty()) {
    throw std::invalid_argument("RobotWithPayload: " + e.front().message());
  }
  bodies.push_back({"payload", p.mass, p.com_E});
  return bodies;
}
}  // namespace

RobotWithPayload::RobotWithPayload(std::shared_ptr<const RobotModel> base, const PayloadParams& payload)
    : RobotModelWrapper(base, with_tool(base, payload), "with a payload"), payload_(payload) {}

void RobotWithPayload::add_dynamics(RobotData& data) const noexcept {
  const RobotData& b = base_data(data);
  const double m = payload_.mass;
  const Eigen::Matrix3d& R = b.X_WE.linear();
  const Eigen::Vector3d r = R * payload_.com_E;
  const Eigen::Vector3d w = b.V_WE.tail<3>();
  const Eigen::Vector3d a_w = b.Jdot_qdot_WE.tail<3>();
  // J_c = J_v - [r]x J_w;  a_c = a_v + a_w x r + w x (w x r)
  const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxJoints> j_w = b.J_WE.bottomRows<3>();
  const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxJoints> j_c = b.J_WE.topRows<3>() - skew(r) * j_w;
  const Eigen::Vector3d a_c = b.Jdot_qdot_WE.head<3>() + a_w.cross(r) + w.cross(w.cross(r));
  const Eigen::Matrix3d I_W = R * payload_.inertia_E * R.transpose();
  // H += m J_c^T J_c + J_w^T I_W J_w
  data.H = b.H + m * j_c.transpose() * j_c + j_w.transpose() * I_W * j_w;
  // h += J_c^T m (a_c - g) + J_w^T (I_W a_w + w x I_W w)
  data.h = b.h + j_c.transpose() * (m * (a_c - gravity_W())) + j_w.transpose() * (I_W * a_w + w.cross(I_W * w));
}

std::shared_ptr<const RobotModel> with_payload(std::shared_ptr<const RobotModel> arm, const PayloadParams& payload) {
  if (payload.mass == 0.0 && payload.inertia_E.isZero(0.0)) return arm;
  return std::make_shared<const RobotWithPayload>(std::move(arm), payload);
}

}  // namespace impctl
