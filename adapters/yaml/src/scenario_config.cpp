#include "impctl/yaml/scenario_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>

#include "field_reader.hpp"
#include "scenario_fields.hpp"
#include "impctl/robot/so3.hpp"
#include "impctl/robot_files/load_robot.hpp"
#include "yaml_util.hpp"

namespace impctl::yaml {

namespace {

using detail::describe;

using detail::Ctx;
using detail::Field;
using detail::TwoLinkKeys;
using detail::kPerJointType;

void add_file_fields(std::vector<Field>& f, const std::string& section, RobotFileName RobotScenario::*file,
                     const std::string& whose) {
  f.push_back({{section + ".model", "", whose + "a URDF (.urdf, through KDL) or an MJCF (.xml, through MuJoCo), its path "
                "relative to the working directory, or paper-two-link: the paper's planar arm from its closed forms "
                "(Eq. 25), its parameters the section's keys below", section == "robot", "path",
                "a URDF (.urdf), an MJCF (.xml) or paper-two-link"},
               [file](Ctx& c, const YAML::Node& n) { c.text(n, (c.s.*file).model); }, true});
  f.push_back({{section + ".tip", "", whose + "the URDF's end-effector link", false, "name", "a link of " + section + ".model"},
               [file](Ctx& c, const YAML::Node& n) { c.text(n, (c.s.*file).tip); }, true});
  f.push_back({{section + ".site", "", whose + "the MJCF's end-effector site", false, "name", "a site of " + section + ".model"},
               [file](Ctx& c, const YAML::Node& n) { c.text(n, (c.s.*file).site); }, true});
}

// robot.link1_length, ... (or controller_model.*): the closed forms' parameters of paper-two-link
void add_two_link_fields(std::vector<Field>& f, const std::string& section, PlanarTwoLinkParams TwoLinkKeys::*arm,
                         const std::string& whose) {
  const auto num = [&](const char* name, const char* unit, const std::string& what, const char* bounds,
                       double PlanarTwoLinkParams::*member) {
    f.push_back({{section + "." + name, unit, whose + what, false, "number", bounds},
                 [arm, member](Ctx& c, const YAML::Node& n) { c.number(n, c.two_link.*arm.*member); }, true});
  };
  num("link1_length", "m", "paper-two-link's link 1 length l1 (Eq. 25; default 0.4)", "> 0", &PlanarTwoLinkParams::link1_length);
  num("link2_length", "m", "paper-two-link's link 2 length l2 (default 0.3)", "> 0", &PlanarTwoLinkParams::link2_length);
  num("link1_mass", "kg", "paper-two-link's link 1 mass m1 (default 8)", "> 0", &PlanarTwoLinkParams::link1_mass);
  num("link2_mass", "kg", "paper-two-link's link 2 mass m2 (default 5)", "> 0", &PlanarTwoLinkParams::link2_mass);
  num("end_mass", "kg", "paper-two-link's end load m_end, a point mass at the tip (default 4)", ">= 0",
      &PlanarTwoLinkParams::end_mass);
  num("link1_com_ratio", "", "paper-two-link's link 1 centre of mass / l1 (0.5: uniform)", "[0, 1]",
      &PlanarTwoLinkParams::link1_com_ratio);
  num("link2_com_ratio", "", "paper-two-link's link 2 centre of mass / l2", "[0, 1]", &PlanarTwoLinkParams::link2_com_ratio);
  num("link1_gyration_ratio", "", "paper-two-link's link 1 radius of gyration about its centre of mass / l1 (0.2887: "
      "slender rod)", ">= 0", &PlanarTwoLinkParams::link1_gyration_ratio);
  num("link2_gyration_ratio", "", "paper-two-link's link 2 radius of gyration / l2", ">= 0",
      &PlanarTwoLinkParams::link2_gyration_ratio);
  f.push_back({{section + ".gravity", "m/s^2", whose + "paper-two-link's gravity in the base frame [gx, gy] (0: a "
                "horizontal plane)", false, "[a, b]", "finite"},
               [arm](Ctx& c, const YAML::Node& n) { c.vec2(n, (c.two_link.*arm).gravity); }, true});
}

const char* const kTwoLinkKeys[] = {"link1_length", "link2_length", "link1_mass", "link2_mass", "end_mass",
                                    "link1_com_ratio", "link2_com_ratio", "link1_gyration_ratio",
                                    "link2_gyration_ratio", "gravity"};

const std::vector<Field>& fields() {
  static const std::vector<Field> table = [] {
    std::vector<Field> f;
    add_file_fields(f, "robot", &RobotScenario::robot_file, "true arm: ");
    add_two_link_fields(f, "robot", &TwoLinkKeys::robot, "true arm: ");
    add_file_fields(f, "controller_model", &RobotScenario::controller_file, "controllers' arm (default: robot): ");
    add_two_link_fields(f, "controller_model", &TwoLinkKeys::belief, "controllers' arm (default: robot's): ");
    f.push_back({{"robot.mjcf", "", "the true arm as an MJCF, for --plant mujoco (default: robot.model if it is an MJCF), "
                  "its path relative to the working directory", false, "path", "an MJCF (.xml) of the same arm"},
                 [](Ctx& c, const YAML::Node& n) { c.text(n, c.s.mujoco_file.model); }, true});
    f.push_back({{"robot.mjcf_site", "", "robot.mjcf's end-effector site (default: robot.site, or robot.tip)", false, "name",
                  "a site of robot.mjcf"},
                 [](Ctx& c, const YAML::Node& n) { c.text(n, c.s.mujoco_file.site); }, true});
    f.push_back({{"task.axes", "", "the end effector's coordinates under impedance control: some of x, y, z (x,y: the "
                  "paper's planar task), or x,y,z,rx,ry,rz (the full pose on SE(3))", true, "axes",
                  "translations, or all three rotations with all three translations"},
                 [](Ctx& c, const YAML::Node& n) {
                   const auto axes = n.IsScalar() ? TaskAxes::parse(n.Scalar()) : std::nullopt;
                   if (axes && axes->unsupported_reason().empty()) {
                     c.s.axes = *axes;
                   } else {
                     c.fail(n, "must be axes among x, y, z, rx, ry, rz, each once, with all of rx, ry, rz or none");
                   }
                 },
                 true});
    f.push_back({{"impedance.compliance_frame", "rad", "the frame C that M, B, K are given in: [roll, pitch, yaw] of R_WC "
                  "(K acts as R K R^T; [0, 0, 0]: the base frame)", false, "[roll, pitch, yaw]", "finite"},
                 [](Ctx& c, const YAML::Node& n) { c.rpy(n, c.s.impedance.compliance_rotation); }});
    f.push_back({{"task.slide_direction", "", "the sliding direction s along the wall, in W (made perpendicular to "
                  "wall.normal)", false, "[x, y, z]", "finite"},
                 [](Ctx& c, const YAML::Node& n) { c.in_world(n, c.s.task.slide_direction); }});
    const auto task = [&](const char* name, const char* unit, const char* what, const char* bounds,
                          double WallSlideTaskParams::*member) {
      f.push_back({{std::string("task.") + name, unit, what, false, "number", bounds},
                   [member](Ctx& c, const YAML::Node& n) { c.number(n, c.s.task.*member); }});
    };
    task("slide_length", "m", "how far x_0 slides along the wall in each cycle's first half", ">= 0",
         &WallSlideTaskParams::slide_length);
    task("depth", "m", "x_0's depth beyond the wall plane while inside", "finite", &WallSlideTaskParams::depth);
    task("period", "s", "one cycle: inside and sliding, then outside and returning", "> 0", &WallSlideTaskParams::period);
    task("start_time", "s", "rest at the start pose before the first cycle", ">= 0", &WallSlideTaskParams::start_time);
    task("approach_time", "s", "x_0's ramp along the wall normal, in and out (0: a step, as Fig. 4)",
         "[0, task.period / 2)", &WallSlideTaskParams::approach_time);
    f.push_back({{"null_space.enabled", "", "DB-IC: a posture impedance in the task's null space (redundant arms)", false,
                  "boolean", ""},
                 [](Ctx& c, const YAML::Node& n) { c.boolean(n, c.s.null_space.enabled); }});
    const auto ns = [&](const char* name, const char* unit, const char* what, const char* bounds,
                        JointVector NullSpaceParams::*member) {
      f.push_back({{std::string("null_space.") + name, unit, what, false, kPerJointType, bounds},
                   [member](Ctx& c, const YAML::Node& n) { c.per_joint(n, c.n, c.s.null_space.*member); }});
    };
    ns("posture", "rad", "q_ns (default: start.q)", "finite", &NullSpaceParams::posture);
    ns("stiffness", "N m/rad", "K_ns", ">= 0", &NullSpaceParams::stiffness);
    ns("damping", "N m s/rad", "D_ns", ">= 0", &NullSpaceParams::damping);
    f.push_back({{"null_space.projector", "", "dynamically_consistent (Khatib; the default) or kinematic", false,
                  "one of dynamically_consistent, kinematic", ""},
                 [](Ctx& c, const YAML::Node& n) {
                   if (n.IsScalar() && (n.Scalar() == "dynamically_consistent" || n.Scalar() == "kinematic")) {
                     c.s.null_space.projector = n.Scalar() == "kinematic" ? NullSpaceProjector::kKinematic
                                                                          : NullSpaceProjector::kDynamicallyConsistent;
                   } else {
                     c.fail(n, "must be one of dynamically_consistent, kinematic");
                   }
                 }});
    f.push_back({{"ik.posture_gain", "", "PB-IC's and IM-IC's IK on a redundant arm: the fraction of the error to "
                  "null_space.posture removed per cycle, in the null space (0: the minimum-norm step, which drifts)",
                  false, "number", "[0, 1]"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.ik_posture_gain); }});
    f.push_back({{"start.q", "rad", "the start configuration, at rest, the end effector outside the wall (with start.x: "
                  "the IK's seed; default 0); start.q or start.x is required", false, kPerJointType, "within the joints' ranges"},
                 [](Ctx& c, const YAML::Node& n) { c.per_joint(n, c.n, c.s.q_start); }});
    f.push_back({{"start.x", "m", "instead of start.q, x_0(0): the task coordinates the arm starts at, at rest (a task of "
                  "translations; the start configuration is solved for it by IK)", false, "a list of m", "reachable"},
                 [](Ctx& c, const YAML::Node& n) {
                   TaskVector x;
                   if (c.task_vector(n, c.m, x)) c.s.x_start = x;
                 }});
    f.push_back({{"start.elbow", "", "a two-joint arm's elbow branch for start.x: up (q2 <= 0) or down", false,
                  "one of up, down", ""},
                 [](Ctx& c, const YAML::Node& n) {
                   if (n.IsScalar() && (n.Scalar() == "up" || n.Scalar() == "down")) {
                     c.s.start_elbow = n.Scalar() == "up" ? ElbowBranch::kUp : ElbowBranch::kDown;
                   } else {
                     c.fail(n, "must be up or down");
                   }
                 }});
    detail::add_scenario_fields(f);
    return f;
  }();
  return table;
}

std::vector<std::string> keys() {
  std::vector<std::string> k;
  for (const auto& f : fields()) k.push_back(f.info.key);
  return k;
}

// the keys, and the keys of the old planar layout (each refused with its replacement)
std::vector<std::string> accepted_keys() {
  std::vector<std::string> k = keys();
  for (const auto& [old_key, replacement] : retired_scenario_keys()) k.push_back(old_key);
  return k;
}

using detail::given;
using detail::value_of;

// the fields of one pass; every problem names its field
void apply(const YAML::Node& root, bool structural, ScenarioLoadResult& result, TwoLinkKeys& arms, int n, int m) {
  bool belief_copied = false;
  for (const auto& f : fields()) {
    if (f.structural != structural) continue;
    // the controllers' closed forms start as the true arm's: a file states how the belief differs
    if (structural && !belief_copied && f.info.key.rfind("controller_model.", 0) == 0) {
      arms.belief = arms.robot;
      belief_copied = true;
    }
    const YAML::Node value = value_of(root, f.info.key);
    if (!value.IsDefined() || value.IsNull()) {
      if (f.info.required) result.errors.push_back({f.info.key, detail::kMissing, "required: " + f.info.description});
      continue;
    }
    Ctx ctx(result.scenario, arms, result.errors, f.info.key, n, m);
    try {
      f.apply(ctx, value);
    } catch (const YAML::Exception& e) {
      result.errors.push_back({f.info.key, describe(value), "could not be read: " + std::string(e.what())});
    }
  }
}

// a section's closed-form keys given in the document
std::vector<std::string> two_link_keys_given(const YAML::Node& root, const std::string& section) {
  std::vector<std::string> out;
  for (const char* item : kTwoLinkKeys) {
    if (given(root, section + "." + item)) out.push_back(section + "." + item);
  }
  return out;
}

// the arm a section names: paper-two-link from `params` (its keys checked), or the file (its
// section's closed-form keys refused: they would be silently ignored)
std::shared_ptr<const RobotModel> load_file(const YAML::Node& root, const RobotFileName& name, const std::string& section,
                                            const PlanarTwoLinkParams& params, ParamErrors& errors) {
  if (name.model == robot_files::kPaperTwoLink) {
    for (const char* key : {"tip", "site"}) {
      if (given(root, section + "." + key)) {
        errors.push_back({section + "." + key, describe(value_of(root, section + "." + key)),
                          "is for a robot file; " + section + ".model is paper-two-link (the closed forms)"});
      }
    }
    ParamErrors invalid = params.validate(section + ".");
    errors.insert(errors.end(), invalid.begin(), invalid.end());
    // invalid parameters: the paper's arm sizes the rest of the file, whose problems are reported
    // too (the errors stop the load)
    return two_link_arm(invalid.empty() ? params : PlanarTwoLinkParams{});
  }
  for (const std::string& key : two_link_keys_given(root, section)) {
    errors.push_back({key, describe(value_of(root, key)), "is a key of paper-two-link; the arm is " + section + ".model (" +
                                                              name.model + "), its parameters come from the file"});
  }
  robot_files::RobotSource source;
  source.model = name.model;
  source.tip = name.tip;
  source.site = name.site;
  robot_files::RobotLoadResult loaded = robot_files::load_robot(source, section + ".");
  errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
  return loaded.model;
}

}  // namespace

const std::vector<FieldInfo>& scenario_fields() {
  static const std::vector<FieldInfo> infos = [] {
    std::vector<FieldInfo> v;
    for (const auto& f : fields()) v.push_back(f.info);
    return v;
  }();
  return infos;
}

const std::vector<std::pair<std::string, std::string>>& retired_scenario_keys() {
  static const std::vector<std::pair<std::string, std::string>> retired = {
      {"task.x_outside", "start.x (x_0(0) = [x_outside, y_low], with task.axes: x,y and robot.model: paper-two-link)"},
      {"task.y_low", "start.x (x_0(0) = [x_outside, y_low])"},
      {"task.x_inside", "task.depth (x_inside - the wall's x: how far x_0 goes beyond the wall)"},
      {"task.y_high", "task.slide_length (y_high - y_low), along task.slide_direction [0, 1]"},
  };
  return retired;
}

namespace {

constexpr int kMaxBaseDepth = 8;

// `base: FILE`: the document is FILE's (its own base resolved first) with this one's keys over it,
// key by key (a section that gives `model` replaces the base's whole); FILE is relative to `dir`. A document that does not parse is left as it is
// (the loader reports it). `chain`: the files on the way, to refuse a cycle.
std::string with_base(const std::string& text, const std::filesystem::path& dir, std::vector<std::string> chain,
                      const std::string& origin, std::vector<std::string>& read, ParamErrors& errors) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return text;
  }
  if (!root.IsMap() || !root["base"].IsDefined()) return text;
  // the file's own problems (a second document, a key given twice) before the merge hides them
  ParamErrors own;
  if (!detail::load_document(text, origin, "(file)", origin, own)) {
    errors.insert(errors.end(), own.begin(), own.end());
    return text;
  }
  const YAML::Node name = root["base"];
  if (!name.IsScalar() || name.Scalar().empty()) {
    errors.push_back({"base", describe(name), "must be the path of a scenario file, relative to this one's directory"});
    return text;
  }
  const std::filesystem::path path = dir / name.Scalar();
  const std::string shown = path.lexically_normal().string();
  if (std::find(chain.begin(), chain.end(), shown) != chain.end() || static_cast<int>(chain.size()) >= kMaxBaseDepth) {
    errors.push_back({"base", "'" + name.Scalar() + "'",
                      "must not lead back to a file already on the way (" + shown + ") nor be more than " +
                          std::to_string(kMaxBaseDepth) + " files deep"});
    return text;
  }
  chain.push_back(shown);
  read.push_back(shown);
  const std::optional<std::string> base_text = detail::read_text_file(shown, "base", errors);
  if (!base_text) return text;
  YAML::Node merged;
  try {
    merged = YAML::Load(with_base(*base_text, path.parent_path(), chain, shown, read, errors));
  } catch (const YAML::Exception& e) {
    errors.push_back({"base", "'" + shown + "'", "must be a valid YAML document: " + std::string(e.what())});
    return text;
  }
  if (!merged.IsMap()) merged = YAML::Node(YAML::NodeType::Map);
  merged.remove("base");
  for (const auto& section : root) {
    const std::string key = section.first.Scalar();
    if (key == "base") continue;
    // a section that names its model is a new arm: it replaces the base's (whose parameters were
    // the base arm's), any other section is merged key by key
    if (section.second.IsMap() && merged[key].IsMap() && !section.second["model"].IsDefined()) {
      for (const auto& item : section.second) merged[key][item.first.Scalar()] = YAML::Clone(item.second);
    } else {
      merged[key] = YAML::Clone(section.second);
    }
  }
  YAML::Emitter out;
  out << merged;
  return out.c_str();
}

}  // namespace

ScenarioSource ScenarioSource::from_file(const std::string& path) {
  ScenarioSource source;
  source.origin_ = path;
  if (auto text = detail::read_text_file(path, "scenario", source.source_errors_)) {
    const std::filesystem::path file(path);
    source.text_ = with_base(*text, file.parent_path(), {file.lexically_normal().string()}, path, source.base_files_,
                             source.source_errors_);
  }
  return source;
}

ScenarioSource ScenarioSource::paper_nominal() {
  return from_string(to_yaml(RobotScenario::paper_nominal()), "<the paper's nominal scenario>");
}

ScenarioSource ScenarioSource::from_string(std::string_view yaml_text, std::string origin) {
  ScenarioSource source;
  source.origin_ = std::move(origin);
  source.text_ = with_base(std::string(yaml_text), ".", {}, source.origin_, source.base_files_, source.source_errors_);
  return source;
}

namespace {

// --set S.model=...: a new arm for section S, whose keys for the other kind of model go with the
// old one (a file's tip and site, paper-two-link's closed forms; a URDF's tip for an MJCF, an
// MJCF's site for a URDF) unless an override gives them
std::vector<Override> with_replaced_models(const std::vector<Override>& overrides) {
  std::vector<Override> out;
  const auto overridden = [&](const std::string& key) {
    return std::any_of(overrides.begin(), overrides.end(), [&](const Override& o) { return o.key == key; });
  };
  for (const Override& o : overrides) {
    for (const std::string section : {"robot", "controller_model"}) {
      if (o.key != section + ".model") continue;
      std::vector<std::string> dropped;
      const auto ends = [&](const char* suffix) {
        const std::string x(suffix);
        return o.value.size() >= x.size() && o.value.compare(o.value.size() - x.size(), x.size(), x) == 0;
      };
      if (o.value == robot_files::kPaperTwoLink) {
        dropped = {section + ".tip", section + ".site"};
      } else {
        for (const char* item : kTwoLinkKeys) dropped.push_back(section + "." + item);
        // an MJCF names its end effector by a site, a URDF by a tip link: the other goes with the old file
        if (ends(".xml")) dropped.push_back(section + ".tip");
        if (ends(".urdf")) dropped.push_back(section + ".site");
      }
      for (const std::string& key : dropped) {
        if (!overridden(key)) out.push_back({key, ""});  // no value: as if absent
      }
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace

ScenarioLoadResult ScenarioSource::load(const std::vector<Override>& given_overrides) const {
  ScenarioLoadResult result;
  result.errors = source_errors_;
  if (!result.errors.empty()) return result;
  const std::vector<Override> overrides = with_replaced_models(given_overrides);
  bool parsed = false;
  const std::vector<std::string> all_keys = accepted_keys();
  const YAML::Node root = detail::parse_with_overrides(text_, origin_, overrides, all_keys, result.errors, parsed);
  if (!parsed) return result;
  if (!root.IsMap()) {
    result.errors.push_back({"(document)", describe(root), "must be a mapping of sections"});
    return result;
  }
  detail::check_known_keys(root, all_keys, result.errors);
  // the old planar layout: each old key named with the key that replaces it (no reinterpretation)
  for (const auto& [old_key, replacement] : retired_scenario_keys()) {
    if (given(root, old_key)) {
      result.errors.push_back({old_key, describe(value_of(root, old_key)), "is no longer a key: give " + replacement});
    }
  }
  // pass 1: the arm's files or closed forms and the task's axes, which size everything else
  const std::size_t before = result.errors.size();
  TwoLinkKeys arms;
  apply(root, true, result, arms, 0, 0);
  RobotScenario& s = result.scenario;
  if (result.errors.size() > before) return result;
  s.robot_model = load_file(root, s.robot_file, "robot", arms.robot, result.errors);
  const bool robot_two_link = s.robot_file.model == robot_files::kPaperTwoLink;
  if (given(root, "controller_model.model")) {
    s.controller_robot_model = load_file(root, s.controller_file, "controller_model", arms.belief, result.errors);
  } else {
    for (const char* key : {"controller_model.tip", "controller_model.site"}) {
      if (given(root, key)) result.errors.push_back({key, describe(value_of(root, key)), "needs controller_model.model"});
    }
    s.controller_file = s.robot_file;
    s.controller_robot_model = s.robot_model;  // the controllers believe the true arm
    const std::vector<std::string> belief_keys = two_link_keys_given(root, "controller_model");
    if (robot_two_link && !belief_keys.empty()) {
      // the believed arm differs from the true one in the keys given
      ParamErrors invalid = arms.belief.validate("controller_model.");
      result.errors.insert(result.errors.end(), invalid.begin(), invalid.end());
      s.controller_robot_model = two_link_arm(invalid.empty() ? arms.belief : PlanarTwoLinkParams{});
    } else {
      for (const std::string& key : belief_keys) {
        result.errors.push_back({key, describe(value_of(root, key)),
                                 "is a key of paper-two-link; the controllers' arm is robot.model's (" + s.robot_file.model +
                                     "): give controller_model.model: paper-two-link to believe the closed forms"});
      }
    }
  }
  if (!s.robot_model) return result;  // a file that did not load: nothing sizes the rest
  // the defaults sized for n joints and m task coordinates
  const int n = s.robot_model->joint_count();
  const int m = s.axes.size();
  s.impedance = ImpedanceParams::identity(m);
  s.pb_loop = InnerLoopParams::zero(n);
  s.im_loop = InnerLoopParams::zero(n);
  s.guard = GuardParams::for_model(*s.robot_model);
  s.null_space.stiffness = JointVector::Zero(n);
  s.null_space.damping = JointVector::Zero(n);
  // pass 2, then what defaults to what was read
  apply(root, false, result, arms, n, m);
  detail::default_believed_tool(root, s);
  if (!given(root, "start.q") && !given(root, "start.x")) {
    result.errors.push_back({"start.q", detail::kMissing, "required: the start configuration [rad], or start.x (the task "
                                                          "coordinates to start at, solved by IK)"});
  }
  if (given(root, "start.q") && given(root, "start.elbow")) {
    result.errors.push_back({"start.q", describe(value_of(root, "start.q")),
                             "conflicts with start.elbow: start.x's IK starts from the elbow's seed or from start.q, "
                             "give one (or leave start.x out: start.q is then the start)"});
  }
  // robot.mjcf, for the MuJoCo plant: an MJCF (read, and its arm checked, when the plant is made)
  if (given(root, "robot.mjcf")) {
    const std::string& mjcf = s.mujoco_file.model;
    if (!(mjcf.size() > 4 && mjcf.compare(mjcf.size() - 4, 4, ".xml") == 0)) {
      result.errors.push_back({"robot.mjcf", "'" + mjcf + "'", "must be an MJCF (.xml) of the same arm"});
    }
  }
  const bool model_is_mjcf = s.robot_file.model.size() > 4 &&
                             s.robot_file.model.compare(s.robot_file.model.size() - 4, 4, ".xml") == 0;
  if (given(root, "robot.mjcf_site") && !given(root, "robot.mjcf") && !model_is_mjcf) {
    result.errors.push_back({"robot.mjcf_site", describe(value_of(root, "robot.mjcf_site")),
                             "needs robot.mjcf (robot.model is '" + s.robot_file.model + "', not an MJCF)"});
  }
  if (!given(root, "start.q")) s.q_start = JointVector::Zero(n);  // start.x's seed
  if (!given(root, "null_space.posture")) s.null_space.posture = s.q_start;
  // the scenario's own checks, but for a field already reported (a value that did not parse kept
  // its valid default, and an invalid arm is the paper's for the rest)
  for (const ParamError& e : s.validate()) {
    const bool reported = std::any_of(result.errors.begin(), result.errors.end(),
                                      [&](const ParamError& r) { return r.field == e.field; });
    if (!reported) result.errors.push_back(e);
  }
  if (!result.errors.empty()) return result;
  // start.x: the configuration solved for it is the start (and the posture's default)
  if (s.x_start && !given(root, "start.q")) {
    s.q_start = start_configuration(s).q;
    if (!given(root, "null_space.posture")) s.null_space.posture = s.q_start;
  }
  result.warnings = discrete_time_warnings(s);
  return result;
}

std::string to_yaml(const RobotScenario& s) {
  const auto n = [](double v) { return format_number(v); };
  const auto list = [](const auto& v) { return detail::yaml_list(Eigen::VectorXd(v)); };
  const auto matrix = [](const auto& m) { return detail::yaml_matrix(Eigen::MatrixXd(m)); };
  // a section: its file, or paper-two-link and the closed forms' parameters
  const auto file = [&](const char* section, const RobotFileName& f, const RobotModel* model) {
    std::string text = std::string(section) + ":\n  model: " + f.model + "\n";
    if (!f.tip.empty()) text += "  tip: " + f.tip + "\n";
    if (!f.site.empty()) text += "  site: " + f.site + "\n";
    if (const PlanarTwoLinkParams* p = two_link_params(model)) {
      text += "  link1_length: " + n(p->link1_length) + "\n  link2_length: " + n(p->link2_length) +
              "\n  link1_mass: " + n(p->link1_mass) + "\n  link2_mass: " + n(p->link2_mass) + "\n  end_mass: " +
              n(p->end_mass) + "\n  link1_com_ratio: " + n(p->link1_com_ratio) + "\n  link2_com_ratio: " +
              n(p->link2_com_ratio) + "\n  link1_gyration_ratio: " + n(p->link1_gyration_ratio) +
              "\n  link2_gyration_ratio: " + n(p->link2_gyration_ratio) + "\n  gravity: [" + n(p->gravity.x()) + ", " +
              n(p->gravity.y()) + "]\n";
    }
    return text;
  };
  // R_WC as [roll, pitch, yaw]: R = Rz(y) Ry(p) Rx(r)
  const Eigen::Matrix3d& r = s.impedance.compliance_rotation;
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2)), yaw = std::atan2(r(1, 0), r(0, 0));
  std::ostringstream os;
  os << file("robot", s.robot_file, s.robot_model.get());
  if (!s.mujoco_file.model.empty()) os << "  mjcf: " << s.mujoco_file.model << "\n";
  if (!s.mujoco_file.site.empty()) os << "  mjcf_site: " << s.mujoco_file.site << "\n";
  // the controllers' arm when it is not the true one, and their scaling
  std::string belief;
  if (s.controller_robot_model && s.controller_robot_model != s.robot_model) {
    belief = file("controller_model", s.controller_file, s.controller_robot_model.get());
  }
  if (s.controller_mass_scale != 1.0) belief += "  mass_scale: " + n(s.controller_mass_scale) + "\n";
  if (s.controller_inertia_scale != 1.0) belief += "  inertia_scale: " + n(s.controller_inertia_scale) + "\n";
  if (!belief.empty()) os << (belief.rfind("controller_model:", 0) == 0 ? "" : "controller_model:\n") << belief;
  os << "task:\n  axes: " << s.axes.to_string() << "\n  slide_direction: " << list(s.task.slide_direction)
     << "\n  slide_length: " << n(s.task.slide_length) << "\n  depth: " << n(s.task.depth) << "\n  period: "
     << n(s.task.period) << "\n  start_time: " << n(s.task.start_time)
     << "\n  approach_time: " << n(s.task.approach_time) << "\n";
  os << detail::scenario_fields_yaml(s, s.axes.size(), matrix, list,
                                     "  compliance_frame: [" + n(roll) + ", " + n(pitch) + ", " + n(yaw) + "]\n");
  os << "null_space:\n  enabled: " << (s.null_space.enabled ? "true" : "false") << "\n  posture: "
     << list(s.null_space.posture) << "\n  stiffness: " << list(s.null_space.stiffness) << "\n  damping: "
     << list(s.null_space.damping) << "\n  projector: "
     << (s.null_space.projector == NullSpaceProjector::kKinematic ? "kinematic" : "dynamically_consistent") << "\n";
  os << "ik:\n  posture_gain: " << n(s.ik_posture_gain) << "\n";
  os << "start:\n";
  if (s.x_start) os << "  x: " << list(*s.x_start) << "\n";
  if (s.start_elbow) os << "  elbow: " << (*s.start_elbow == ElbowBranch::kUp ? "up" : "down") << "\n";
  if (!s.start_elbow) os << "  q: " << list(s.q_start) << "\n";
  return os.str();
}

}  // namespace impctl::yaml
