#include "impctl/kdl/kdl_robot_model.hpp"

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace impctl::kdl {

namespace {

// One data's solvers and buffers: KDL's solvers keep internal state, so each RobotData gets its
// own, all sized here (after this, a compute allocates nothing: tests/test_robot_models.cpp).
struct KdlWorkspace final : RobotWorkspace {
  explicit KdlWorkspace(const KDL::Chain& chain, const KDL::Vector& gravity)
      : fk(chain),
        jac(chain),
        jac_dot(chain),
        dyn(chain, gravity),
        q(chain.getNrOfJoints()),
        qdot(chain.getNrOfJoints()),
        q_vel(chain.getNrOfJoints()),
        coriolis(chain.getNrOfJoints()),
        gravity_torque(chain.getNrOfJoints()),
        mass(chain.getNrOfJoints()),
        jacobian(chain.getNrOfJoints()) {
    jac_dot.setHybridRepresentation();  // reference point E's origin, expressed in W: as J_WE
  }
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jac;
  KDL::ChainJntToJacDotSolver jac_dot;
  KDL::ChainDynParam dyn;
  KDL::JntArray q, qdot;
  KDL::JntArrayVel q_vel;
  KDL::JntArray coriolis, gravity_torque;
  KDL::JntSpaceInertiaMatrix mass;
  KDL::Jacobian jacobian;
  KDL::Frame frame;
  KDL::Twist jdot_qdot;
};

class KdlRobotModel final : public RobotModel {
 public:
  KdlRobotModel(KDL::Chain chain, std::vector<JointInfo> joints, std::vector<BodyInfo> bodies, std::string base,
                std::string tip, const Eigen::Vector3d& gravity_W, std::string source, std::vector<double> armature)
      : RobotModel(std::move(joints), std::move(bodies), std::move(base), std::move(tip), gravity_W, std::move(source)),
        chain_(std::move(chain)),
        armature_(std::move(armature)) {}

 protected:
  std::unique_ptr<RobotWorkspace> make_workspace() const override {
    const Eigen::Vector3d& g = gravity_W();
    return std::make_unique<KdlWorkspace>(chain_, KDL::Vector(g.x(), g.y(), g.z()));
  }

  void do_compute_kinematics(RobotData& d) const noexcept override {
    auto& w = static_cast<KdlWorkspace&>(*d.workspace);
    w.q.data = d.q;
    pose_and_jacobian(w, d);
  }

  void do_compute(RobotData& d) const noexcept override {
    auto& w = static_cast<KdlWorkspace&>(*d.workspace);
    w.q.data = d.q;
    w.qdot.data = d.qdot;
    pose_and_jacobian(w, d);
    d.V_WE.noalias() = d.J_WE * d.qdot;
    w.q_vel.q.data = d.q;
    w.q_vel.qdot.data = d.qdot;
    w.jac_dot.JntToJacDot(w.q_vel, w.jdot_qdot);  // seg_nr -1: the whole chain, up to E
    for (int i = 0; i < 3; ++i) {
      d.Jdot_qdot_WE(i) = w.jdot_qdot.vel(i);
      d.Jdot_qdot_WE(3 + i) = w.jdot_qdot.rot(i);
    }
    w.dyn.JntToMass(w.q, w.mass);
    w.dyn.JntToCoriolis(w.q, w.qdot, w.coriolis);
    w.dyn.JntToGravity(w.q, w.gravity_torque);
    d.H = w.mass.data;
    for (std::size_t i = 0; i < armature_.size(); ++i) d.H(static_cast<int>(i), static_cast<int>(i)) += armature_[i];
    d.h = w.coriolis.data + w.gravity_torque.data;
  }

 private:
  void pose_and_jacobian(KdlWorkspace& w, RobotData& d) const noexcept {
    w.fk.JntToCart(w.q, w.frame);  // segment -1: the tip
    for (int r = 0; r < 3; ++r) {
      d.X_WE.translation()(r) = w.frame.p(r);
      for (int c = 0; c < 3; ++c) d.X_WE.linear()(r, c) = w.frame.M(r, c);
    }
    w.jac.JntToJac(w.q, w.jacobian);  // rows: vx vy vz wx wy wz, at E's origin, in W
    d.J_WE = w.jacobian.data;
  }

  KDL::Chain chain_;
  std::vector<double> armature_;
};

KdlLoadResult load(const urdf::ModelInterfaceSharedPtr& urdf_model, const std::string& origin,
                   const KdlLoadOptions& options, const std::string& prefix) {
  KdlLoadResult r;
  ParamChecker check(r.errors);
  if (!urdf_model) {
    check.fail(prefix + "model", origin, "must be a readable URDF (urdfdom could not parse it; its message is above)");
    return r;
  }
  KDL::Tree tree;
  if (!kdl_parser::treeFromUrdfModel(*urdf_model, tree)) {
    check.fail(prefix + "model", origin, "must be a URDF that kdl_parser can turn into a tree");
    return r;
  }
  const std::string base = options.base_link.empty() ? urdf_model->getRoot()->name : options.base_link;
  if (!urdf_model->getLink(base)) {
    check.fail(prefix + "base", base, "must name a link of " + origin);
  }
  if (options.tip_link.empty()) {
    check.fail(prefix + "tip", "(missing)", "must name the end-effector link of " + origin);
  } else if (!urdf_model->getLink(options.tip_link)) {
    check.fail(prefix + "tip", options.tip_link, "must name a link of " + origin);
  }
  if (!r.errors.empty()) return r;
  // the tip must hang below the base: KDL would also build a chain up the tree (its joints
  // reversed), which is not a robot on a fixed base
  bool below = false;
  for (auto link = urdf_model->getLink(options.tip_link); link; link = link->getParent()) {
    if (link->name == base) below = true;
  }
  KDL::Chain chain;
  if (!below || !tree.getChain(base, options.tip_link, chain)) {
    check.fail(prefix + "tip", options.tip_link, "must be a link below the base link '" + base + "' in " + origin);
    return r;
  }
  std::vector<JointInfo> joints;
  std::vector<BodyInfo> bodies;
  for (const KDL::Segment& segment : chain.segments) {
    const KDL::Joint& joint = segment.getJoint();
    if (joint.getType() == KDL::Joint::None) {
      // kdl_parser turns a floating or planar joint into a fixed one, with only a warning
      const auto urdf_joint = urdf_model->getJoint(joint.getName());
      if (urdf_joint && (urdf_joint->type == urdf::Joint::FLOATING || urdf_joint->type == urdf::Joint::PLANAR)) {
        check.fail(prefix + "tip", options.tip_link,
                   "the chain passes joint '" + joint.getName() +
                       "', a floating or planar joint: impctl takes revolute, continuous, prismatic and fixed joints");
      }
    } else {
      const auto urdf_joint = urdf_model->getJoint(joint.getName());
      JointInfo info{joint.getName(),
                     joint.getType() <= KDL::Joint::RotZ ? JointType::kRevolute : JointType::kPrismatic};
      // KDL's types: RotAxis, RotX, RotY, RotZ, TransAxis, TransX, TransY, TransZ, None (in that order)
      if (urdf_joint && urdf_joint->limits && urdf_joint->type != urdf::Joint::CONTINUOUS) {
        info.position_min = urdf_joint->limits->lower;
        info.position_max = urdf_joint->limits->upper;
      }
      if (urdf_joint && urdf_joint->limits) {
        if (urdf_joint->limits->velocity > 0.0) info.velocity_max = urdf_joint->limits->velocity;
        if (urdf_joint->limits->effort > 0.0) info.effort_max = urdf_joint->limits->effort;
      }
      joints.push_back(info);
    }
    const KDL::RigidBodyInertia& inertia = segment.getInertia();
    const KDL::Vector com = inertia.getCOG();
    bodies.push_back(BodyInfo{segment.getName(), inertia.getMass(), Eigen::Vector3d(com.x(), com.y(), com.z())});
  }
  const int n = static_cast<int>(joints.size());
  if (n == 0) {
    check.fail(prefix + "tip", options.tip_link, "must be reached from '" + base + "' through at least one moving joint");
  } else if (n > kMaxJoints) {
    check.fail(prefix + "tip", options.tip_link,
               "the chain from '" + base + "' has " + std::to_string(n) + " moving joints; impctl takes at most " +
                   std::to_string(kMaxJoints) + " (kMaxJoints, impctl/robot/joint_space.hpp)");
  }
  if (!options.armature.empty() && static_cast<int>(options.armature.size()) != n) {
    check.fail(prefix + "armature", std::to_string(options.armature.size()) + " values",
               "must give one value per moving joint (" + std::to_string(n) + ")");
  }
  for (std::size_t i = 0; i < options.armature.size(); ++i) {
    check.nonnegative(prefix + "armature[" + std::to_string(i) + "]", options.armature[i], "kg m^2");
  }
  const Eigen::Vector3d gravity = options.gravity_W.value_or(Eigen::Vector3d(0.0, 0.0, -9.81));
  for (int i = 0; i < 3; ++i) check.finite(prefix + "gravity", gravity(i), "m/s^2");
  if (!r.errors.empty()) return r;
  r.model = std::make_unique<KdlRobotModel>(std::move(chain), std::move(joints), std::move(bodies), base,
                                            options.tip_link, gravity, origin, options.armature);
  return r;
}

}  // namespace

KdlLoadResult load_urdf(const std::string& path, const KdlLoadOptions& options, const std::string& prefix) {
  std::ifstream in(path);
  if (!in) {
    KdlLoadResult r;
    ParamChecker(r.errors).fail(prefix + "model", path, "must be a readable file");
    return r;
  }
  std::stringstream text;
  text << in.rdbuf();
  return load(urdf::parseURDF(text.str()), path, options, prefix);
}

KdlLoadResult load_urdf_string(const std::string& urdf_xml, const KdlLoadOptions& options, const std::string& prefix,
                               const std::string& origin) {
  return load(urdf::parseURDF(urdf_xml), origin, options, prefix);
}

}  // namespace impctl::kdl
