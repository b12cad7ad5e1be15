#include "impctl/robot_files/load_robot.hpp"

#include "impctl/kdl/kdl_robot_model.hpp"
#include "impctl/mujoco/mujoco_robot_model.hpp"
#include "impctl/robot/planar_two_link_model.hpp"

namespace impctl::robot_files {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

RobotLoadResult load_robot(const RobotSource& source, const std::string& prefix) {
  RobotLoadResult r;
  ParamChecker check(r.errors);
  const bool urdf = ends_with(source.model, ".urdf");
  const bool mjcf = ends_with(source.model, ".xml");
  const bool analytic = source.model == kPaperTwoLink;
  if (!urdf && !mjcf && !analytic) {
    check.fail(prefix + "model", source.model.empty() ? "(missing)" : source.model,
               std::string("must be a URDF (.urdf), an MJCF (.xml) or ") + kPaperTwoLink);
    return r;
  }
  if (!urdf && !source.tip.empty()) check.fail(prefix + "tip", source.tip, "is for a URDF; an MJCF names its site");
  if (!mjcf && !source.site.empty()) check.fail(prefix + "site", source.site, "is for an MJCF; a URDF names its tip link");
  if (!urdf && !source.base.empty()) check.fail(prefix + "base", source.base, "is for a URDF");
  if (!urdf && !source.armature.empty()) {
    check.fail(prefix + "armature", std::to_string(source.armature.size()) + " values",
               "is for a URDF (an MJCF has its own armature)");
  }
  if (!r.errors.empty()) return r;
  if (urdf) {
    kdl::KdlLoadOptions o{source.base, source.tip, source.gravity_W, source.armature};
    auto loaded = kdl::load_urdf(source.model, o, prefix);
    r.errors = std::move(loaded.errors);
    r.model = std::move(loaded.model);
    r.backend = "kdl";
  } else if (mjcf) {
    mujoco::MujocoLoadOptions o{source.site, source.gravity_W};
    auto loaded = mujoco::load_mjcf(source.model, o, prefix);
    r.errors = std::move(loaded.errors);
    r.model = std::move(loaded.model);
    r.poses = std::move(loaded.poses);
    r.notes = std::move(loaded.notes);
    r.backend = "mujoco";
  } else {
    PlanarTwoLinkParams p;
    if (source.gravity_W) {
      if ((*source.gravity_W).z() != 0.0) {
        check.fail(prefix + "gravity", format_number((*source.gravity_W).z()),
                   "the planar arm's gravity lies in its x-y plane: z must be 0");
      }
      p.gravity = source.gravity_W->head<2>();
    }
    for (auto& e : p.validate(prefix)) r.errors.push_back(e);
    if (r.errors.empty()) r.model = std::make_shared<PlanarTwoLinkModel>(p);
    r.backend = "analytic";
  }
  return r;
}

}  // namespace impctl::robot_files
