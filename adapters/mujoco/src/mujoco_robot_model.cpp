#include "impctl/mujoco/mujoco_robot_model.hpp"

#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "impctl/robot/model_file.hpp"
#include "mjcf_compat.hpp"
#include "mujoco_messages.hpp"

namespace impctl::mujoco {

using detail::route_mujoco_messages;
using detail::WarningCollector;

namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const noexcept { mj_deleteData(d); }
};

// One RobotData's mjData and Jacobian buffers (MuJoCo's row-major 3 x nv blocks), made once.
struct MujocoWorkspace final : RobotWorkspace {
  explicit MujocoWorkspace(const mjModel* m)
      : data(mj_makeData(m)),
        jacp(static_cast<std::size_t>(3 * m->nv)),
        jacr(static_cast<std::size_t>(3 * m->nv)),
        point_jacp(static_cast<std::size_t>(3 * m->nv)),
        point_jacr(static_cast<std::size_t>(3 * m->nv)),
        full_m(static_cast<std::size_t>(m->nv * m->nv)) {}
  std::unique_ptr<mjData, DataDeleter> data;
  std::vector<mjtNum> jacp, jacr, point_jacp, point_jacr, full_m;
};

class MujocoRobotModel final : public RobotModel {
 public:
  MujocoRobotModel(std::unique_ptr<mjModel, ModelDeleter> model, int site, std::vector<JointInfo> joints,
                   std::vector<BodyInfo> bodies, std::string site_name, std::string source)
      : RobotModel(std::move(joints), std::move(bodies), "world", std::move(site_name),
                   Eigen::Vector3d(model->opt.gravity[0], model->opt.gravity[1], model->opt.gravity[2]),
                   std::move(source)),
        m_(std::move(model)),
        site_(site) {}

 protected:
  std::unique_ptr<RobotWorkspace> make_workspace() const override { return std::make_unique<MujocoWorkspace>(m_.get()); }

  void do_compute_kinematics(RobotData& d) const noexcept override {
    auto& w = static_cast<MujocoWorkspace&>(*d.workspace);
    set_state(d, w, false);
    mj_kinematics(m_.get(), w.data.get());
    mj_comPos(m_.get(), w.data.get());  // cdof, for the Jacobians
    pose_and_jacobian(w, d);
  }

  void do_compute_motion(RobotData& d) const noexcept override {
    auto& w = static_cast<MujocoWorkspace&>(*d.workspace);
    set_state(d, w, true);
    mj_kinematics(m_.get(), w.data.get());
    mj_comPos(m_.get(), w.data.get());
    pose_and_jacobian(w, d);
    d.V_WE.noalias() = d.J_WE * d.qdot;
    jacobian_dot_qdot(w, d);
  }

  void do_compute(RobotData& d) const noexcept override {
    const mjModel* m = m_.get();
    auto& w = static_cast<MujocoWorkspace&>(*d.workspace);
    mjData* md = w.data.get();
    set_state(d, w, true);
    mj_kinematics(m, md);
    mj_comPos(m, md);
    mj_crb(m, md);      // qM, with armature
    mj_comVel(m, md);   // cvel, cdof_dot
    mj_rne(m, md, 0, md->qfrc_bias);  // h: the torque for zero acceleration
    pose_and_jacobian(w, d);
    const int nv = m->nv;
    mj_fullM(m, w.full_m.data(), md->qM);
    for (int r = 0; r < nv; ++r) {
      for (int c = 0; c < nv; ++c) d.H(r, c) = w.full_m[static_cast<std::size_t>(r * nv + c)];
      d.h(r) = md->qfrc_bias[r];
    }
    d.V_WE.noalias() = d.J_WE * d.qdot;
    jacobian_dot_qdot(w, d);
  }

 private:
  void set_state(const RobotData& d, MujocoWorkspace& w, bool with_velocity) const noexcept {
    const mjModel* m = m_.get();
    for (int j = 0; j < m->njnt; ++j) {
      w.data->qpos[m->jnt_qposadr[j]] = d.q(j);
      w.data->qvel[m->jnt_dofadr[j]] = with_velocity ? d.qdot(j) : 0.0;
    }
  }

  void pose_and_jacobian(MujocoWorkspace& w, RobotData& d) const noexcept {
    const mjModel* m = m_.get();
    const mjData* md = w.data.get();
    for (int r = 0; r < 3; ++r) {
      d.X_WE.translation()(r) = md->site_xpos[3 * site_ + r];
      for (int c = 0; c < 3; ++c) d.X_WE.linear()(r, c) = md->site_xmat[9 * site_ + 3 * r + c];
    }
    mj_jacSite(m, md, w.jacp.data(), w.jacr.data(), site_);
    for (int j = 0; j < m->njnt; ++j) {
      const int dof = m->jnt_dofadr[j];
      for (int r = 0; r < 3; ++r) {
        d.J_WE(r, j) = w.jacp[static_cast<std::size_t>(r * m->nv + dof)];
        d.J_WE(3 + r, j) = w.jacr[static_cast<std::size_t>(r * m->nv + dof)];
      }
    }
  }

  // Jdot qdot = sum_i (d/dt J_i) qdot_i, the column derivatives of the header's comment
  void jacobian_dot_qdot(MujocoWorkspace& w, RobotData& d) const noexcept {
    const mjModel* m = m_.get();
    const mjData* md = w.data.get();
    const Eigen::Vector3d p_E = d.X_WE.translation();
    const Eigen::Vector3d v_E = d.V_WE.head<3>();
    d.Jdot_qdot_WE.setZero();
    for (int i = 0; i < m->njnt; ++i) {
      const Eigen::Vector3d z(md->xaxis[3 * i], md->xaxis[3 * i + 1], md->xaxis[3 * i + 2]);
      const Eigen::Vector3d a(md->xanchor[3 * i], md->xanchor[3 * i + 1], md->xanchor[3 * i + 2]);
      // the angular velocity of the joint's body and the velocity of the anchor on it
      mj_jac(m, md, w.point_jacp.data(), w.point_jacr.data(), md->xanchor + 3 * i, m->jnt_bodyid[i]);
      Eigen::Vector3d w_b = Eigen::Vector3d::Zero(), v_a = Eigen::Vector3d::Zero();
      for (int r = 0; r < 3; ++r) {
        for (int j = 0; j < m->njnt; ++j) {
          const auto k = static_cast<std::size_t>(r * m->nv + m->jnt_dofadr[j]);
          w_b(r) += w.point_jacr[k] * d.qdot(j);
          v_a(r) += w.point_jacp[k] * d.qdot(j);
        }
      }
      const Eigen::Vector3d z_dot = w_b.cross(z);
      if (m->jnt_type[i] == mjJNT_HINGE) {
        d.Jdot_qdot_WE.head<3>() += (z_dot.cross(p_E - a) + z.cross(v_E - v_a)) * d.qdot(i);
        d.Jdot_qdot_WE.tail<3>() += z_dot * d.qdot(i);
      } else {
        d.Jdot_qdot_WE.head<3>() += z_dot * d.qdot(i);
      }
    }
  }

  std::unique_ptr<mjModel, ModelDeleter> m_;
  int site_;
};

std::string name_of(const mjModel* m, int type, int id, const char* fallback) {
  const char* name = mj_id2name(m, type, id);
  return name != nullptr ? name : std::string(fallback) + std::to_string(id);
}

}  // namespace

namespace {

// The MJCF and every file it includes, bounded before MuJoCo reads them (model_file.hpp): each
// file within kMaxModelFileBytes, the bodies of all of them within kMaxModelBodies, includes at
// most kMaxIncludeDepth deep and none of them including itself (directly or through others),
// which MuJoCo 2.2.2 would follow until its stack ran out. An include's file is relative to the
// main file's folder, as MuJoCo resolves it.
constexpr int kMaxIncludeDepth = 8;

bool check_mjcf_files(const std::string& path, const std::string& folder, std::vector<std::string>& stack, int& bodies,
                      const std::string& field, ParamErrors& errors) {
  ParamChecker check(errors);
  const std::optional<std::string> text = read_model_file(path, field, errors);
  if (!text) return false;
  bodies += count_xml_elements(*text, "body");
  if (bodies > kMaxModelBodies) {
    check.fail(field, stack.front(),
               "has more than " + std::to_string(kMaxModelBodies) + " bodies (with its includes); impctl reads at most " +
                   std::to_string(kMaxModelBodies) + " (kMaxModelBodies, impctl/robot/model_file.hpp)");
    return false;
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text->data(), text->size()) != tinyxml2::XML_SUCCESS) {
    check.fail(field, path, std::string("must be well-formed XML: ") + doc.ErrorStr());
    return false;
  }
  // every <include file="..."/>, at any depth of the document (a stack, not recursion)
  std::vector<const tinyxml2::XMLElement*> todo{doc.RootElement()};
  while (!todo.empty()) {
    const tinyxml2::XMLElement* e = todo.back();
    todo.pop_back();
    if (e == nullptr) continue;
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) todo.push_back(c);
    if (std::string_view(e->Name()) != "include") continue;
    const char* file = e->Attribute("file");
    if (file == nullptr) continue;  // MuJoCo reports it
    const std::string included = (!folder.empty() && file[0] != '/') ? folder + "/" + file : std::string(file);
    std::error_code ec;
    const std::string canonical = std::filesystem::weakly_canonical(included, ec).string();
    if (std::find(stack.begin(), stack.end(), canonical) != stack.end()) {
      check.fail(field, stack.front(), "includes itself ('" + std::string(file) + "' in " + path + ")");
      return false;
    }
    if (static_cast<int>(stack.size()) >= kMaxIncludeDepth) {
      check.fail(field, stack.front(), "nests its includes more than " + std::to_string(kMaxIncludeDepth) + " deep");
      return false;
    }
    stack.push_back(canonical);
    const bool ok = check_mjcf_files(included, folder, stack, bodies, field, errors);
    stack.pop_back();
    if (!ok) return false;
  }
  return true;
}

// What the compiled model says, checked: finite, non-negative masses and inertias, finite
// frames and joint axes (MuJoCo 2.2.2 reads "nan" as a number).
void check_compiled(const mjModel* m, const std::string& path, const std::string& field, ParamChecker& check) {
  for (int b = 1; b < m->nbody; ++b) {
    const std::string where = "body '" + name_of(m, mjOBJ_BODY, b, "body") + "' of " + path;
    const double mass = m->body_mass[b];
    if (!std::isfinite(mass) || mass < 0.0) {
      check.fail(field, where, "its mass " + format_number(mass) + " must be a finite number >= 0 [kg]");
    }
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      finite = finite && std::isfinite(m->body_inertia[3 * b + k]) && std::isfinite(m->body_pos[3 * b + k]) &&
               std::isfinite(m->body_ipos[3 * b + k]);
      if (m->body_inertia[3 * b + k] < 0.0) {
        check.fail(field, where, "its inertia must be positive semi-definite (a principal moment is negative)");
      }
    }
    for (int k = 0; k < 4; ++k) finite = finite && std::isfinite(m->body_quat[4 * b + k]);
    if (!finite) check.fail(field, where, "its inertia and frame must be finite");
  }
  for (int j = 0; j < m->njnt; ++j) {
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(m->jnt_axis[3 * j + k]) || !std::isfinite(m->jnt_pos[3 * j + k])) {
        check.fail(field, "joint '" + name_of(m, mjOBJ_JOINT, j, "joint") + "' of " + path, "its axis must be finite");
        break;
      }
    }
  }
}

}  // namespace

MujocoLoadResult load_mjcf(const std::string& path, const MujocoLoadOptions& options, const std::string& prefix) {
  MujocoLoadResult r;
  ParamChecker check(r.errors);
  {
    std::error_code ec;
    std::vector<std::string> stack{std::filesystem::weakly_canonical(path, ec).string()};
    int bodies = 0;
    const std::string folder = std::filesystem::path(path).parent_path().string();
    if (!check_mjcf_files(path, folder, stack, bodies, prefix + "model", r.errors)) return r;
  }
  // the file as it comes (mjcf_compat.hpp): rewritten, and compiled from memory, only where it must be
  std::string adapted;
  {
    const std::optional<std::string> text = read_model_file(path, prefix + "model", r.errors);
    if (!text) return r;
    tinyxml2::XMLDocument doc;
    doc.Parse(text->data(), text->size());  // well-formed: check_mjcf_files parsed it
    std::error_code ec;
    const std::string folder = std::filesystem::absolute(path, ec).parent_path().string();
    detail::MjcfAdaptation a = detail::adapt_mjcf(doc, folder, prefix + "model", path, r.errors);
    if (!r.errors.empty()) return r;
    if (a.changed) {
      tinyxml2::XMLPrinter printer;
      doc.Print(&printer);
      adapted = printer.CStr();
    }
    for (const std::string& note : a.notes) detail::print_note_once(note);
    r.notes = std::move(a.notes);
  }
  char error[1000] = "";
  route_mujoco_messages();
  std::string warned;
  std::unique_ptr<mjModel, ModelDeleter> m;
  {
    const WarningCollector collector;
    if (adapted.empty()) {
      m.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
    } else {
      m.reset(detail::load_xml_text(adapted, error, sizeof error));
    }
    warned = collector.text();
  }
  if (!m) {
    check.fail(prefix + "model", path,
               std::string("must be an MJCF that MuJoCo ") + mj_versionString() + " loads: " + error +
                   (warned.empty() ? "" : " (MuJoCo warned: " + warned + ")"));
    return r;
  }
  if (!warned.empty()) std::fprintf(stderr, "impctl: warning: MuJoCo, loading %s: %s\n", path.c_str(), warned.c_str());
  std::vector<JointInfo> joints;
  for (int j = 0; j < m->njnt; ++j) {
    const std::string name = name_of(m.get(), mjOBJ_JOINT, j, "joint");
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
      check.fail(prefix + "model", path,
                 "joint '" + name + "' is a free or ball joint: impctl's robots have hinge and slide joints only");
      continue;
    }
    JointInfo info{name, m->jnt_type[j] == mjJNT_HINGE ? JointType::kRevolute : JointType::kPrismatic};
    if (m->jnt_limited[j]) {
      info.position_min = m->jnt_range[2 * j];
      info.position_max = m->jnt_range[2 * j + 1];
    }
    joints.push_back(info);
  }
  // effort limits from the actuators on each joint: a force limit, or a motor's control range times its gain and gear
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT) continue;
    const int j = m->actuator_trnid[2 * a];
    if (j < 0 || j >= static_cast<int>(joints.size())) continue;
    double limit = JointInfo::kInf;
    if (m->actuator_forcelimited[a]) {
      limit = std::max(std::abs(m->actuator_forcerange[2 * a]), std::abs(m->actuator_forcerange[2 * a + 1]));
    } else if (m->actuator_ctrllimited[a] && m->actuator_biastype[a] == mjBIAS_NONE) {
      limit = std::max(std::abs(m->actuator_ctrlrange[2 * a]), std::abs(m->actuator_ctrlrange[2 * a + 1])) *
              std::abs(m->actuator_gainprm[mjNGAIN * a] * m->actuator_gear[6 * a]);
    }
    joints[static_cast<std::size_t>(j)].effort_max = limit;
  }
  const int n = m->njnt;
  if (n == 0) check.fail(prefix + "model", path, "must have at least one hinge or slide joint");
  if (n > kMaxJoints) {
    check.fail(prefix + "model", path,
               "has " + std::to_string(n) + " joints; impctl takes at most " + std::to_string(kMaxJoints) +
                   " (kMaxJoints, impctl/robot/joint_space.hpp)");
  }
  const int site = options.site.empty() ? -1 : mj_name2id(m.get(), mjOBJ_SITE, options.site.c_str());
  if (site < 0) {
    std::string sites;
    for (int s = 0; s < m->nsite; ++s) sites += (s ? ", " : "") + name_of(m.get(), mjOBJ_SITE, s, "site");
    check.fail(prefix + "site", options.site.empty() ? "(missing)" : options.site,
               "must name a site of " + path + (sites.empty() ? " (it has none)" : " (its sites: " + sites + ")"));
  }
  if (options.gravity_W) {
    for (int i = 0; i < 3; ++i) {
      if (check.finite(prefix + "gravity", (*options.gravity_W)(i), "m/s^2")) m->opt.gravity[i] = (*options.gravity_W)(i);
    }
  }
  if (!r.errors.empty()) return r;
  check_compiled(m.get(), path, prefix + "model", check);
  if (!r.errors.empty()) return r;
  std::vector<BodyInfo> bodies;
  for (int b = 1; b < m->nbody; ++b) {  // body 0 is the world
    if (m->body_weldid[b] == 0) continue;  // welded to the world (a base body): it does not move
    bodies.push_back(BodyInfo{name_of(m.get(), mjOBJ_BODY, b, "body"), m->body_mass[b],
                              Eigen::Vector3d(m->body_ipos[3 * b], m->body_ipos[3 * b + 1], m->body_ipos[3 * b + 2])});
  }
  // the keyframes, as poses of the robot's joints (in the model's joint order)
  for (int k = 0; k < m->nkey; ++k) {
    NamedPose pose{name_of(m.get(), mjOBJ_KEY, k, "key"), JointVector(m->njnt)};
    for (int j = 0; j < m->njnt; ++j) pose.q(j) = m->key_qpos[k * m->nq + m->jnt_qposadr[j]];
    r.poses.push_back(std::move(pose));
  }
  r.model = std::make_unique<MujocoRobotModel>(std::move(m), site, std::move(joints), std::move(bodies), options.site, path);
  return r;
}

}  // namespace impctl::mujoco
