#include "impctl/kdl/kdl_robot_model.hpp"

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include "impctl/robot/model_file.hpp"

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
        rne(chain, gravity),
        q(chain.getNrOfJoints()),
        qdot(chain.getNrOfJoints()),
        no_qddot(chain.getNrOfJoints()),
        q_vel(chain.getNrOfJoints()),
        bias(chain.getNrOfJoints()),
        no_wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero()),
        mass(chain.getNrOfJoints()),
        jacobian(chain.getNrOfJoints()) {
    jac_dot.setHybridRepresentation();  // reference point E's origin, expressed in W: as J_WE
  }
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jac;
  KDL::ChainJntToJacDotSolver jac_dot;
  KDL::ChainDynParam dyn;        // H
  KDL::ChainIdSolver_RNE rne;    // h = C(q, qdot) qdot + g(q): one recursion at qddot = 0
  KDL::JntArray q, qdot, no_qddot;
  KDL::JntArrayVel q_vel;
  KDL::JntArray bias;
  KDL::Wrenches no_wrenches;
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

  void do_compute_motion(RobotData& d) const noexcept override {
    auto& w = static_cast<KdlWorkspace&>(*d.workspace);
    motion(w, d);
  }

  void do_compute(RobotData& d) const noexcept override {
    auto& w = static_cast<KdlWorkspace&>(*d.workspace);
    motion(w, d);
    w.dyn.JntToMass(w.q, w.mass);
    // h in one Newton-Euler pass (ChainDynParam's JntToCoriolis and JntToGravity are one each)
    w.rne.CartToJnt(w.q, w.qdot, w.no_qddot, w.no_wrenches, w.bias);
    d.H = w.mass.data;
    for (std::size_t i = 0; i < armature_.size(); ++i) d.H(static_cast<int>(i), static_cast<int>(i)) += armature_[i];
    d.h = w.bias.data;
  }

 private:
  // the pose, J, V and Jdot qdot
  void motion(KdlWorkspace& w, RobotData& d) const noexcept {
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
  }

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

// What a URDF says of a link on the chain, checked: a finite, non-negative mass, a finite,
// symmetric positive semi-definite rotational inertia (a negative or NaN one would make H
// indefinite or NaN), a finite frame and joint axis.
void check_segment(const KDL::Segment& segment, const std::string& origin, const std::string& prefix,
                   ParamChecker& check) {
  const std::string where = "link '" + segment.getName() + "' of " + origin;
  const KDL::RigidBodyInertia& inertia = segment.getInertia();
  const double mass = inertia.getMass();
  if (!std::isfinite(mass) || mass < 0.0) {
    check.fail(prefix + "model", where, "its mass " + format_number(mass) + " must be a finite number >= 0 [kg]");
  }
  const KDL::RotationalInertia rot = inertia.getRotationalInertia();
  Eigen::Matrix3d i;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) i(r, c) = rot.data[3 * r + c];
  }
  if (!i.allFinite()) {
    check.fail(prefix + "model", where, "its inertia must be finite");
  } else {
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i, Eigen::EigenvaluesOnly).eigenvalues()(0);
    if (smallest < -1e-12 * std::max(1.0, i.trace())) {
      check.fail(prefix + "model", where,
                 "its inertia must be positive semi-definite (its smallest eigenvalue is " + format_number(smallest) +
                     " kg m^2)");
    }
  }
  const KDL::Frame f = segment.getFrameToTip();
  const KDL::Vector axis = segment.getJoint().JointAxis();
  bool finite = std::isfinite(axis.x()) && std::isfinite(axis.y()) && std::isfinite(axis.z()) &&
                std::isfinite(f.p.x()) && std::isfinite(f.p.y()) && std::isfinite(f.p.z());
  for (int k = 0; k < 9; ++k) finite = finite && std::isfinite(f.M.data[k]);
  if (!finite) check.fail(prefix + "model", where, "its joint's origin and axis must be finite");
}

KdlLoadResult load(const urdf::ModelInterfaceSharedPtr& urdf_model, const std::string& origin,
                   const KdlLoadOptions& options, const std::string& prefix) {
  KdlLoadResult r;
  ParamChecker check(r.errors);
  if (!urdf_model) {
    check.fail(prefix + "model", origin, "must be a readable URDF (urdfdom could not parse it; its message is above)");
    return r;
  }
  // urdfdom accepts a link that is a child twice, making a cycle (a -> b -> a), which
  // kdl_parser's recursion would follow until the stack ran out: walked first, without
  // recursion, every link met once
  {
    std::set<std::string> seen;
    std::vector<urdf::LinkConstSharedPtr> todo{urdf_model->getRoot()};
    while (!todo.empty()) {
      const urdf::LinkConstSharedPtr link = todo.back();
      todo.pop_back();
      if (!link) continue;
      if (!seen.insert(link->name).second) {
        check.fail(prefix + "model", origin,
                   "must be a tree of links: link '" + link->name + "' is reached twice (a cycle, or two parents)");
        // a cycle of child links is a cycle of shared pointers: broken here, or the model leaks
        for (auto& entry : urdf_model->links_) {
          entry.second->child_links.clear();
          entry.second->child_joints.clear();
        }
        return r;
      }
      for (const auto& child : link->child_links) todo.push_back(child);
    }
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
  // the file's leaf links (none below them), where an end effector usually is: named in the
  // tip's errors, so that the user need not read the file to find one
  const auto leaves = [&]() {
    std::vector<urdf::LinkSharedPtr> links;
    urdf_model->getLinks(links);
    std::vector<std::string> names;
    for (const auto& link : links) {
      if (link && link->child_links.empty()) names.push_back(link->name);
    }
    std::sort(names.begin(), names.end());
    std::string text;
    for (std::size_t i = 0; i < names.size() && i < 8; ++i) text += (i ? ", " : "") + names[i];
    if (names.size() > 8) text += ", ... (" + std::to_string(names.size()) + " in all)";
    return names.empty() ? std::string() : " (its leaf links: " + text + ")";
  };
  if (options.tip_link.empty()) {
    check.fail(prefix + "tip", "(missing)", "must name the end-effector link of " + origin + leaves());
  } else if (!urdf_model->getLink(options.tip_link)) {
    check.fail(prefix + "tip", options.tip_link, "must name a link of " + origin + leaves());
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
      // a <mimic> joint is another joint's position times a factor: KDL's chain (and so impctl)
      // would treat it as a joint of its own, with its own torque, which the robot does not have
      if (urdf_joint && urdf_joint->mimic) {
        check.fail(prefix + "model", origin,
                   "joint '" + joint.getName() + "' mimics joint '" + urdf_joint->mimic->joint_name +
                       "' (<mimic>): impctl models independent joints only; end the chain (" + prefix +
                       "tip) before it, or make it fixed");
      }
      joints.push_back(info);
    }
    const KDL::RigidBodyInertia& inertia = segment.getInertia();
    const KDL::Vector com = inertia.getCOG();
    check_segment(segment, origin, prefix, check);
    // a segment before the chain's first moving joint is fixed to the base: not a moving body
    if (!joints.empty()) {
      bodies.push_back(BodyInfo{segment.getName(), inertia.getMass(), Eigen::Vector3d(com.x(), com.y(), com.z())});
    }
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
    check.nonnegative(joint_entry(prefix + "armature", static_cast<int>(i)), options.armature[i], "kg m^2");
  }
  const Eigen::Vector3d gravity = options.gravity_W.value_or(Eigen::Vector3d(0.0, 0.0, -9.81));
  for (int i = 0; i < 3; ++i) check.finite(prefix + "gravity", gravity(i), "m/s^2");
  if (!r.errors.empty()) return r;
  r.model = std::make_unique<KdlRobotModel>(std::move(chain), std::move(joints), std::move(bodies), base,
                                            options.tip_link, gravity, origin, options.armature);
  return r;
}

}  // namespace

namespace {

// the text bounded before urdfdom parses it (model_file.hpp); urdfdom's own failures (it throws
// on some malformed numbers) become an error naming the file
KdlLoadResult parse_and_load(const std::string& text, const std::string& origin, const KdlLoadOptions& options,
                             const std::string& prefix) {
  KdlLoadResult r;
  if (const int links = count_xml_elements(text, "link"); links > kMaxModelBodies) {
    ParamChecker(r.errors).fail(prefix + "model", origin,
                                "has " + std::to_string(links) + " links; impctl reads at most " +
                                    std::to_string(kMaxModelBodies) + " (kMaxModelBodies, impctl/robot/model_file.hpp)");
    return r;
  }
  // a xacro file saved as .urdf: urdfdom would read its macros as unknown elements and report a
  // missing link; say what it is instead
  if (text.find("<xacro:") != std::string::npos || text.find("${") != std::string::npos) {
    ParamChecker(r.errors).fail(prefix + "model", origin,
                                "is a xacro file (it has <xacro:...> elements or ${...} expressions), not a URDF: "
                                "expand it first, `xacro FILE > arm.urdf`, and give that");
    return r;
  }
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    ParamChecker(r.errors).fail(prefix + "model", origin, std::string("must be a readable URDF: ") + e.what());
    return r;
  }
  // urdfdom 3.1 keeps a link whose <inertial> it cannot read ("nan"), with a default one: a
  // massless link, the error only logged. Each link's mass as written must be the one read.
  tinyxml2::XMLDocument doc;
  if (model && doc.Parse(text.data(), text.size()) == tinyxml2::XML_SUCCESS && doc.RootElement() != nullptr) {
    for (const tinyxml2::XMLElement* l = doc.RootElement()->FirstChildElement("link"); l != nullptr;
         l = l->NextSiblingElement("link")) {
      const char* name = l->Attribute("name");
      const tinyxml2::XMLElement* inertial = l->FirstChildElement("inertial");
      if (name == nullptr || inertial == nullptr) continue;
      const urdf::LinkConstSharedPtr link = model->getLink(name);
      const tinyxml2::XMLElement* mass = inertial->FirstChildElement("mass");
      double written = 0.0;
      const bool read = mass != nullptr && mass->QueryDoubleAttribute("value", &written) == tinyxml2::XML_SUCCESS;
      if (link && (!link->inertial || (read && !(written == link->inertial->mass)))) {
        ParamChecker(r.errors).fail(prefix + "model", "link '" + std::string(name) + "' of " + origin,
                                    "its <inertial> must be readable (mass and inertia finite numbers; urdfdom's "
                                    "message is above)");
      }
    }
    if (!r.errors.empty()) return r;
  }
  return load(model, origin, options, prefix);
}

}  // namespace

KdlLoadResult load_urdf(const std::string& path, const KdlLoadOptions& options, const std::string& prefix) {
  KdlLoadResult r;
  const std::optional<std::string> text = read_model_file(path, prefix + "model", r.errors);
  if (!text) return r;
  return parse_and_load(*text, path, options, prefix);
}

KdlLoadResult load_urdf_string(const std::string& urdf_xml, const KdlLoadOptions& options, const std::string& prefix,
                               const std::string& origin) {
  if (urdf_xml.size() > kMaxModelFileBytes) {
    KdlLoadResult r;
    ParamChecker(r.errors).fail(prefix + "model", origin,
                                "must be at most " + std::to_string(kMaxModelFileBytes) + " bytes (a model file's size limit)");
    return r;
  }
  return parse_and_load(urdf_xml, origin, options, prefix);
}

}  // namespace impctl::kdl
