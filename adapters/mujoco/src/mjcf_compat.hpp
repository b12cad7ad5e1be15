#pragma once
// Published MJCF files as they come (MuJoCo Menagerie's layout), read by MuJoCo 2.2.2. Such a
// file is written for a newer MuJoCo and for a viewer: it may name an integrator 2.2.2 does not
// know, and its visual meshes (often left out of a copy, or behind git LFS) may be missing even
// where every body's inertial is explicit. adapt_mjcf rewrites the parsed document so that 2.2.2
// compiles what the file means for impctl, and says what it changed:
//
//   <option integrator="implicitfast"> (a keyword 2.2.2 lacks)   removed, with a note: a robot
//       model's terms do not depend on it, and the MuJoCo plant steps with its own integrator
//   a <mesh> or <texture> asset whose file is missing, used only by geoms that add no mass
//       (their bodies' <inertial> is explicit, or the compiler's inertiafromgeom is "false")
//       the asset and those geoms removed, with a note naming the file
//   a missing mesh that defines a body's mass                 an error naming the file and the body
//   a relative <include file>, meshdir, texturedir, assetdir   made absolute (from the file's folder),
//       so that the rewritten text compiles from memory as the file would from its folder

#include <string>
#include <vector>

#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include "impctl/param_error.hpp"

namespace impctl::mujoco::detail {

struct MjcfAdaptation {
  bool changed = false;             ///< the document differs from the file: compile it from memory
  std::vector<std::string> notes;   ///< one sentence per change the user should know of
};

/// `folder`: the MJCF's folder (absolute); `field` and `origin` name the file in errors and notes.
/// Errors go to `errors` (the document is then not to be compiled).
MjcfAdaptation adapt_mjcf(tinyxml2::XMLDocument& doc, const std::string& folder, const std::string& field,
                          const std::string& origin, ParamErrors& errors);

/// MJCF text compiled from memory (a virtual file): nothing is written beside the robot's file.
/// Null on failure, with MuJoCo's message in `error`. The caller collects MuJoCo's warnings.
mjModel* load_xml_text(const std::string& xml, char* error, int error_size);

/// the integrators MuJoCo 2.2.2 knows (its <option integrator> keywords)
bool known_integrator(const char* name);

}  // namespace impctl::mujoco::detail
