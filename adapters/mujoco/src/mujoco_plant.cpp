#include "impctl/mujoco/mujoco_plant.hpp"

#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include <optional>

#include "impctl/robot/model_file.hpp"
#include "mjcf_compat.hpp"
#include "mujoco_messages.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

namespace impctl::mujoco {

using detail::route_mujoco_messages;
using detail::WarningCollector;

namespace {

std::string text_of(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}
std::string text_of(const Eigen::Vector3d& v) { return text_of(v.x()) + " " + text_of(v.y()) + " " + text_of(v.z()); }

// every element named `tag` below `e`, in document order
void collect(tinyxml2::XMLElement* e, const char* tag, std::vector<tinyxml2::XMLElement*>& out) {
  for (tinyxml2::XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    if (std::strcmp(c->Name(), tag) == 0) out.push_back(c);
    collect(c, tag, out);
  }
}

tinyxml2::XMLElement* child(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement* parent, const char* tag) {
  tinyxml2::XMLElement* e = doc.NewElement(tag);
  parent->InsertEndChild(e);
  return e;
}

// the rotation taking x to n (the plate's local x is the wall's normal)
Eigen::Quaterniond x_to(const Eigen::Vector3d& n) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), n.normalized());
}

}  // namespace

struct MujocoPlant::Impl {
  mjModel* m = nullptr;
  std::string xml;
  std::vector<int> qpos, dof, actuators;  // the robot's joints' addresses, their motors
  std::vector<JointInfo> joints;          // their names and kinds
  int site = -1, ft_site = -1, tool_body = -1, tip_geom = -1, plate_geom = -1, plate_qpos = -1;
  int force_adr = -1, torque_adr = -1;
  Eigen::Vector3d wall_normal = Eigen::Vector3d::UnitX();
  Wall wall{WallParams{}};    // its damping B_e and friction law, applied to the end effector in contact
  ~Impl() {
    if (m != nullptr) mj_deleteModel(m);
  }
};



struct MujocoPlant::Data final : PlantData {
  explicit Data(const mjModel* m) : d(mj_makeData(m)) {}
  ~Data() override { mj_deleteData(d); }
  Data(const Data&) = delete;
  Data& operator=(const Data&) = delete;
  mjData* d;
  bool sensed = false;
  // of the last mj_step2: the contact wrench F_int_W at E, its being, the wrist load
  SpatialVector contact_W = SpatialVector::Zero();
  SpatialVector applied_W = SpatialVector::Zero();  // the wall's damping and friction, applied this step
  bool in_contact = false;
  SpatialVector wrist_W = SpatialVector::Zero();
  bool wrist_valid = false;
};

// what the last mj_forward or mj_step2 found, before integrating: the contact (the force the end
// effector exerts on the plate, with its moment about E) and the wrist sensors' load, in W
void MujocoPlant::record(PlantData& data) const {
  auto& w = static_cast<Data&>(data);
  const mjModel* m = impl_->m;
  const mjData* d = w.d;
  w.contact_W.setZero();
  w.in_contact = false;
  const Eigen::Vector3d p_E = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * impl_->site);
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool tip_first = c.geom1 == impl_->tip_geom && c.geom2 == impl_->plate_geom;
    const bool plate_first = c.geom1 == impl_->plate_geom && c.geom2 == impl_->tip_geom;
    if (!tip_first && !plate_first) continue;
    mjtNum local[6];
    mj_contactForce(m, d, i, local);  // in the contact frame (normal from geom1 to geom2): on geom2 from geom1
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(c.frame);
    Eigen::Vector3d f = frame.transpose() * Eigen::Vector3d(local[0], local[1], local[2]);
    if (plate_first) f = -f;  // then f was the plate's on the tip: the tip's on the plate is its opposite
    if (local[0] > 0.0) w.in_contact = true;
    w.contact_W.head<3>() += f;
    w.contact_W.tail<3>() += (Eigen::Map<const Eigen::Vector3d>(c.pos) - p_E).cross(f);
  }
  // MuJoCo's force and torque sensors at impctl_ft (at E), in the site's frame: measured (the
  // static load test), 2.2.2 reports the wrench the parent (the flange) exerts on the child (the
  // tool): a tool at rest reads minus its weight. The tool's load on the flange is its opposite.
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WS(d->site_xmat + 9 * impl_->ft_site);
  w.wrist_W.head<3>() = -(R_WS * Eigen::Map<const Eigen::Vector3d>(d->sensordata + impl_->force_adr));
  w.wrist_W.tail<3>() = -(R_WS * Eigen::Map<const Eigen::Vector3d>(d->sensordata + impl_->torque_adr));
}

MujocoPlant::MujocoPlant(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MujocoPlant::~MujocoPlant() = default;

std::unique_ptr<MujocoPlant> MujocoPlant::make(const MujocoPlantSpec& spec, ParamErrors& errors,
                                               const std::string& prefix) {
  const std::size_t before = errors.size();
  ParamChecker check(errors);
  check.positive(prefix + "step", spec.step, "s");
  check.positive(prefix + "tip_radius", spec.tip_radius, "m");
  check.positive(prefix + "plate_mass", spec.plate_mass, "kg");
  for (const ParamError& e : spec.wall.validate("wall.")) errors.push_back(e);
  for (const ParamError& e : spec.tool.validate("tool.")) errors.push_back(e);
  if (errors.size() > before) return nullptr;
  const std::string origin = spec.mjcf_path.empty() ? std::string("(generated)") : spec.mjcf_path;
  // the file bounded as every model file is (model_file.hpp) before it is parsed
  std::string text = spec.mjcf_text;
  if (!spec.mjcf_path.empty()) {
    std::optional<std::string> read = read_model_file(spec.mjcf_path, prefix + "model", errors);
    if (!read) return nullptr;
    text = std::move(*read);
  }
  if (const int bodies = count_xml_elements(text, "body"); bodies > kMaxModelBodies) {
    errors.push_back({prefix + "model", "'" + origin + "'",
                      "has " + std::to_string(bodies) + " bodies; impctl reads at most " + std::to_string(kMaxModelBodies)});
    return nullptr;
  }
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLError parsed = doc.Parse(text.data(), text.size());
  tinyxml2::XMLElement* root = doc.RootElement();
  if (parsed != tinyxml2::XML_SUCCESS || root == nullptr || std::strcmp(root->Name(), "mujoco") != 0) {
    errors.push_back({prefix + "model", "'" + origin + "'", "must be an MJCF file (a <mujoco> XML document)"});
    return nullptr;
  }
  std::vector<tinyxml2::XMLElement*> found;
  collect(root, "include", found);
  if (!found.empty()) {
    errors.push_back({prefix + "model", "'" + origin + "'", "has <include>: give the MuJoCo plant one file"});
    return nullptr;
  }
  tinyxml2::XMLElement* world = root->FirstChildElement("worldbody");
  std::vector<tinyxml2::XMLElement*> sites;
  if (world != nullptr) collect(world, "site", sites);
  tinyxml2::XMLElement* site = nullptr;
  for (auto* s : sites) {
    if (const char* name = s->Attribute("name"); name != nullptr && spec.site == name) site = s;
  }
  if (site == nullptr || std::strcmp(site->Parent()->ToElement()->Name(), "body") != 0) {
    errors.push_back({prefix + "site", "'" + spec.site + "'", "must name a site on a body of " + origin});
    return nullptr;
  }
  // the file as it comes (mjcf_compat.hpp): assets relative to its folder, an integrator 2.2.2
  // lacks and missing visual meshes left out; its keyframes dropped (they set the file's joints,
  // not the plant's, which adds the wall's slide: the scenario's start sets the state)
  {
    std::error_code ec;
    const std::string folder = spec.mjcf_path.empty() ? std::filesystem::current_path(ec).string()
                                                      : std::filesystem::absolute(spec.mjcf_path, ec).parent_path().string();
    const std::size_t had = errors.size();
    const detail::MjcfAdaptation a = detail::adapt_mjcf(doc, folder, prefix + "model", origin, errors);
    if (errors.size() > had) return nullptr;
    for (const std::string& note : a.notes) detail::print_note_once(note);
    while (tinyxml2::XMLElement* k = root->FirstChildElement("keyframe")) root->DeleteChild(k);
  }
  // the robot: every geom without contacts, every joint without limits, its actuators removed
  found.clear();
  collect(root, "geom", found);
  for (auto* g : found) {
    g->SetAttribute("contype", 0);
    g->SetAttribute("conaffinity", 0);
  }
  std::vector<tinyxml2::XMLElement*> joints;
  collect(world, "joint", joints);
  for (auto* j : joints) j->SetAttribute("limited", "false");
  while (tinyxml2::XMLElement* a = root->FirstChildElement("actuator")) root->DeleteChild(a);
  // the tool on E: a welded body at the site's pose
  tinyxml2::XMLElement* tool = doc.NewElement("body");
  site->Parent()->InsertEndChild(tool);
  tool->SetAttribute("name", "impctl_tool");
  for (const char* a : {"pos", "quat", "axisangle", "euler", "xyaxes", "zaxis"}) {
    if (const char* v = site->Attribute(a)) tool->SetAttribute(a, v);
  }
  tinyxml2::XMLElement* inertial = child(doc, tool, "inertial");
  inertial->SetAttribute("pos", text_of(spec.tool.com_E).c_str());
  inertial->SetAttribute("mass", text_of(std::max(spec.tool.mass, 1e-9)).c_str());
  const Eigen::Matrix3d& I = spec.tool.inertia_E;
  const double floor = 1e-12;  // MuJoCo wants a positive inertia: a massless tool gets a negligible one
  inertial->SetAttribute("fullinertia", (text_of(I(0, 0) + floor) + " " + text_of(I(1, 1) + floor) + " " +
                                         text_of(I(2, 2) + floor) + " " + text_of(I(0, 1)) + " " + text_of(I(0, 2)) +
                                         " " + text_of(I(1, 2)))
                                            .c_str());
  tinyxml2::XMLElement* ft = child(doc, tool, "site");
  ft->SetAttribute("name", "impctl_ft");
  const std::string solref = text_of(2.0 * spec.step) + " 1";
  // the sphere and the plate: the only pair that collides (contype 2), hard and frictionless (the
  // wall's friction is applied at E in advance(); the header says why)
  const auto touching = [&](tinyxml2::XMLElement* g) {
    g->SetAttribute("contype", 2);
    g->SetAttribute("conaffinity", 2);
    g->SetAttribute("condim", 1);
    g->SetAttribute("solref", solref.c_str());
    g->SetAttribute("solimp", "0.9999 0.9999 0.001");
    g->SetAttribute("margin", 0);
  };
  tinyxml2::XMLElement* tip = child(doc, tool, "geom");
  tip->SetAttribute("name", "impctl_tip");
  tip->SetAttribute("type", "sphere");
  tip->SetAttribute("size", text_of(spec.tip_radius).c_str());
  touching(tip);
  // the wall: a plate on a spring along the normal, its face tip_radius beyond the plane
  const Eigen::Vector3d n = spec.wall.normal.normalized();
  const Eigen::Quaterniond R = x_to(n);
  tinyxml2::XMLElement* wall = child(doc, world, "body");
  wall->SetAttribute("name", "impctl_wall");
  wall->SetAttribute("pos", text_of(Eigen::Vector3d(spec.wall.point + spec.tip_radius * n)).c_str());
  wall->SetAttribute("quat", (text_of(R.w()) + " " + text_of(R.x()) + " " + text_of(R.y()) + " " + text_of(R.z())).c_str());
  tinyxml2::XMLElement* slide = child(doc, wall, "joint");
  slide->SetAttribute("name", "impctl_wall_slide");
  slide->SetAttribute("type", "slide");
  slide->SetAttribute("axis", "1 0 0");
  slide->SetAttribute("limited", "false");
  slide->SetAttribute("stiffness", text_of(spec.wall.stiffness).c_str());
  // B_e acts on the end effector in contact (advance(); the header says why), not on the plate
  slide->SetAttribute("damping", 0);
  const double thickness = 0.01, half = 1.0;  // [m] half-extents: 1 cm thick, 2 m square
  tinyxml2::XMLElement* plate_inertial = child(doc, wall, "inertial");
  plate_inertial->SetAttribute("pos", (text_of(thickness) + " 0 0").c_str());
  plate_inertial->SetAttribute("mass", text_of(spec.plate_mass).c_str());
  const double Ip = spec.plate_mass * half * half / 3.0;
  plate_inertial->SetAttribute("diaginertia", (text_of(2.0 * Ip) + " " + text_of(Ip) + " " + text_of(Ip)).c_str());
  tinyxml2::XMLElement* plate = child(doc, wall, "geom");
  plate->SetAttribute("name", "impctl_plate");
  plate->SetAttribute("type", "box");
  plate->SetAttribute("pos", (text_of(thickness) + " 0 0").c_str());
  plate->SetAttribute("size", (text_of(thickness) + " " + text_of(half) + " " + text_of(half)).c_str());
  touching(plate);
  plate->SetAttribute("rgba", "0.6 0.7 0.9 0.4");
  // torque motors on the robot's joints; the wrist sensor; the step
  tinyxml2::XMLElement* actuator = child(doc, root, "actuator");
  for (auto* j : joints) {
    const char* type = j->Attribute("type");
    const char* name = j->Attribute("name");
    if (name == nullptr) {
      errors.push_back({prefix + "model", "'" + origin + "'", "has a joint without a name (the motors name them)"});
      return nullptr;
    }
    if (type != nullptr && std::strcmp(type, "hinge") != 0 && std::strcmp(type, "slide") != 0) continue;
    tinyxml2::XMLElement* motor = child(doc, actuator, "motor");
    motor->SetAttribute("name", (std::string("impctl_motor_") + name).c_str());
    motor->SetAttribute("joint", name);
    motor->SetAttribute("gear", "1");
    motor->SetAttribute("ctrllimited", "false");
  }
  tinyxml2::XMLElement* sensor = child(doc, root, "sensor");
  tinyxml2::XMLElement* force = child(doc, sensor, "force");
  force->SetAttribute("name", "impctl_force");
  force->SetAttribute("site", "impctl_ft");
  tinyxml2::XMLElement* torque = child(doc, sensor, "torque");
  torque->SetAttribute("name", "impctl_torque");
  torque->SetAttribute("site", "impctl_ft");
  tinyxml2::XMLElement* option = root->FirstChildElement("option");
  if (option == nullptr) {
    option = doc.NewElement("option");
    root->InsertFirstChild(option);
  }
  option->SetAttribute("timestep", text_of(spec.step).c_str());
  option->SetAttribute("integrator", "Euler");

  auto impl = std::make_unique<Impl>();
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  impl->xml = printer.CStr();
  char error[1000] = "";
  route_mujoco_messages();
  std::string warned;
  {
    const WarningCollector collector;
    impl->m = detail::load_xml_text(impl->xml, error, sizeof error);
    warned = collector.text();
  }
  if (impl->m == nullptr) {
    errors.push_back({prefix + "model", "'" + origin + "'",
                      std::string("MuJoCo cannot compile the plant: ") + error +
                          (warned.empty() ? "" : " (MuJoCo warned: " + warned + ")")});
    return nullptr;
  }
  if (!warned.empty()) std::fprintf(stderr, "impctl: warning: MuJoCo, compiling the plant of %s: %s\n", origin.c_str(), warned.c_str());
  const mjModel* m = impl->m;
  for (auto* j : joints) {
    const int id = mj_name2id(m, mjOBJ_JOINT, j->Attribute("name"));
    if (id < 0 || (m->jnt_type[id] != mjJNT_HINGE && m->jnt_type[id] != mjJNT_SLIDE)) continue;
    impl->joints.push_back({j->Attribute("name"), m->jnt_type[id] == mjJNT_HINGE ? JointType::kRevolute : JointType::kPrismatic});
    impl->qpos.push_back(m->jnt_qposadr[id]);
    impl->dof.push_back(m->jnt_dofadr[id]);
    impl->actuators.push_back(mj_name2id(m, mjOBJ_ACTUATOR, (std::string("impctl_motor_") + j->Attribute("name")).c_str()));
  }
  if (impl->qpos.empty() || impl->qpos.size() > static_cast<std::size_t>(kMaxJoints)) {
    errors.push_back({prefix + "model", "'" + origin + "'",
                      "must have 1 to " + std::to_string(kMaxJoints) + " hinge or slide joints"});
    return nullptr;
  }
  impl->site = mj_name2id(m, mjOBJ_SITE, spec.site.c_str());
  impl->ft_site = mj_name2id(m, mjOBJ_SITE, "impctl_ft");
  impl->tool_body = mj_name2id(m, mjOBJ_BODY, "impctl_tool");
  impl->tip_geom = mj_name2id(m, mjOBJ_GEOM, "impctl_tip");
  impl->plate_geom = mj_name2id(m, mjOBJ_GEOM, "impctl_plate");
  impl->plate_qpos = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "impctl_wall_slide")];
  impl->wall_normal = n;
  WallParams law = spec.wall;
  law.normal = n;
  impl->wall = Wall(law);
  impl->force_adr = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "impctl_force")];
  impl->torque_adr = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "impctl_torque")];
  return std::unique_ptr<MujocoPlant>(new MujocoPlant(std::move(impl)));
}

int MujocoPlant::joint_count() const noexcept { return static_cast<int>(impl_->qpos.size()); }
double MujocoPlant::step() const noexcept { return impl_->m->opt.timestep; }
Eigen::Vector3d MujocoPlant::gravity_W() const noexcept {
  return Eigen::Vector3d(impl_->m->opt.gravity[0], impl_->m->opt.gravity[1], impl_->m->opt.gravity[2]);
}
const std::string& MujocoPlant::xml() const noexcept { return impl_->xml; }
const std::vector<JointInfo>& MujocoPlant::joints() const noexcept { return impl_->joints; }

std::unique_ptr<PlantData> MujocoPlant::make_data() const { return std::make_unique<Data>(impl_->m); }

double MujocoPlant::plate_displacement(const PlantData& data) const {
  return static_cast<const Data&>(data).d->qpos[impl_->plate_qpos];
}

void MujocoPlant::reset(const JointVector& q, const JointVector& qdot, PlantData& data) const {
  auto& w = static_cast<Data&>(data);
  mj_resetData(impl_->m, w.d);
  for (std::size_t i = 0; i < impl_->qpos.size(); ++i) {
    w.d->qpos[impl_->qpos[i]] = q(static_cast<Eigen::Index>(i));
    w.d->qvel[impl_->dof[i]] = qdot(static_cast<Eigen::Index>(i));
  }
  w.sensed = false;
  w.contact_W.setZero();
  w.applied_W.setZero();
  w.in_contact = false;
  w.wrist_valid = false;
}

void MujocoPlant::sense(PlantData& data, PlantState& state) const {
  auto& w = static_cast<Data&>(data);
  const mjModel* m = impl_->m;
  mjData* d = w.d;
  if (!w.sensed) mj_step1(m, d);  // positions, velocities, collisions, qfrc_bias
  const bool first = !w.wrist_valid;
  w.sensed = true;
  for (std::size_t i = 0; i < impl_->qpos.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    state.q(k) = d->qpos[impl_->qpos[i]];
    state.qdot(k) = d->qvel[impl_->dof[i]];
    state.bias(k) = d->qfrc_bias[impl_->dof[i]];
  }
  const int s = impl_->site;
  state.X_WE.translation() = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * s);
  state.X_WE.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * s);
  mjtNum v[6];  // [rotation; translation] at the site, world-aligned
  mj_objectVelocity(m, d, mjOBJ_SITE, s, v, 0);
  state.V_WE << v[3], v[4], v[5], v[0], v[1], v[2];
  if (first) {
    // before any mj_step2 nothing was measured: the arm held at rest (ctrl = qfrc_bias) shows its
    // contact and the tool's load at this state
    for (std::size_t i = 0; i < impl_->actuators.size(); ++i) d->ctrl[impl_->actuators[i]] = d->qfrc_bias[impl_->dof[i]];
    mj_forward(m, d);
    record(w);
    w.wrist_valid = true;
  }
  state.contact_W = w.contact_W;
  state.in_contact = w.in_contact;
  state.has_wrist_load = true;
  state.wrist_load_W = w.wrist_W;
}

void MujocoPlant::advance(const JointVector& tau, const SpatialVector& F_ext_W, PlantData& data) const {
  auto& w = static_cast<Data&>(data);
  const mjModel* m = impl_->m;
  mjData* d = w.d;
  if (!w.sensed) mj_step1(m, d);
  for (std::size_t i = 0; i < impl_->actuators.size(); ++i) d->ctrl[impl_->actuators[i]] = tau(static_cast<Eigen::Index>(i));
  // while the end effector touches the wall, on the environment at E (the plate's push is the
  // last step's):
  //   the damping  B_e (v_E . n) n, never making the normal force pull (the built-in wall's
  //                max(0, K_e d + B_e ddot))
  //   the friction mu F_n v_t / sqrt(|v_t|^2 + v_s^2), F_n the push and the damping (Wall::friction)
  w.applied_W.setZero();
  const WallParams& wall = impl_->wall.params();
  if ((wall.damping > 0.0 || wall.friction > 0.0) && w.in_contact) {
    mjtNum v[6];
    mj_objectVelocity(m, d, mjOBJ_SITE, impl_->site, v, 0);
    const Eigen::Vector3d v_E(v[3], v[4], v[5]);
    const Eigen::Vector3d& normal = impl_->wall_normal;
    const double push = w.contact_W.head<3>().dot(normal);
    const double damping = std::max(-push, wall.damping * v_E.dot(normal));
    w.applied_W.head<3>() = damping * normal + impl_->wall.friction(push + damping, v_E);
  }
  // the end effector exerts F_ext (and the wall's damping and friction) on the environment: the
  // tool receives their opposite at E (a Cartesian force on the tool's body, at its centre of
  // mass, so that the wrist sensor sees it)
  const SpatialVector on_environment = F_ext_W + w.applied_W;
  const int b = impl_->tool_body;
  const Eigen::Vector3d f = -on_environment.head<3>();
  const Eigen::Vector3d arm = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * impl_->site) -
                              Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b);
  const Eigen::Vector3d n = -on_environment.tail<3>() + arm.cross(f);
  for (int i = 0; i < 3; ++i) {
    d->xfrc_applied[6 * b + i] = f(i);
    d->xfrc_applied[6 * b + 3 + i] = n(i);
  }
  mj_step2(m, d);  // actuation, acceleration, constraints, acceleration sensors; then Euler
  w.sensed = false;
  record(w);
  w.contact_W += w.applied_W;  // F_int: the plate's push, the wall's damping and its friction
}

std::string planar_two_link_mjcf(double l1, double l2, double m1, double m2, double end_mass, double c1, double c2,
                                 double I1, double I2, const Eigen::Vector2d& gravity) {
  // the end load folded into link 2 (its mass, centre of mass and inertia about it)
  const double M2 = m2 + end_mass;
  const double com2 = (m2 * c2 * l2 + end_mass * l2) / M2;
  const double J2 = I2 + m2 * std::pow(c2 * l2 - com2, 2) + end_mass * std::pow(l2 - com2, 2);
  const double floor = 1e-9;  // MuJoCo wants a positive inertia; a point-mass link gets a negligible one
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"planar_two_link\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "  <option gravity=\"" << gravity.x() << " " << gravity.y() << " 0\"/>\n"
    << "  <worldbody>\n"
    << "    <body name=\"link1\">\n"
    << "      <joint name=\"joint1\" type=\"hinge\" axis=\"0 0 1\"/>\n"
    << "      <inertial pos=\"" << c1 * l1 << " 0 0\" mass=\"" << m1 << "\" diaginertia=\"" << I1 + floor << " "
    << I1 + floor << " " << I1 + floor << "\"/>\n"
    << "      <body name=\"link2\" pos=\"" << l1 << " 0 0\">\n"
    << "        <joint name=\"joint2\" type=\"hinge\" axis=\"0 0 1\"/>\n"
    << "        <inertial pos=\"" << com2 << " 0 0\" mass=\"" << M2 << "\" diaginertia=\"" << J2 + floor << " "
    << J2 + floor << " " << J2 + floor << "\"/>\n"
    << "        <site name=\"tip\" pos=\"" << l2 << " 0 0\"/>\n"
    << "      </body>\n    </body>\n  </worldbody>\n</mujoco>\n";
  return x.str();
}

}  // namespace impctl::mujoco
