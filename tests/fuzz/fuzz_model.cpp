// libFuzzer target: a robot-model loader on arbitrary text, a URDF through KDL
// (IMPCTL_FUZZ_FORMAT=0) or an MJCF through MuJoCo (1). Checked: nothing crashes, hangs or
// throws; every rejection names a field and a constraint; an accepted model's terms at the middle
// of its joint ranges have a symmetric H wherever they are finite. The tip (a URDF's last named
// link) and the site (an MJCF's last named site) are taken from the text, so that inputs can
// reach an accepted model.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#if IMPCTL_FUZZ_FORMAT == 0
#include "impctl/kdl/kdl_robot_model.hpp"
#else
#include "impctl/mujoco/mujoco_robot_model.hpp"
#endif

namespace {

using namespace impctl;

[[noreturn]] void violated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "impctl fuzz: invariant violated: %s\n%s\n", what, detail.c_str());
  std::abort();
}

// the value of the last `key="..."` or `key='...'` in text, or ""
std::string last_attribute(const std::string& text, const std::string& key) {
  const std::size_t at = text.rfind(key + "=");
  if (at == std::string::npos || at + key.size() + 2 > text.size()) return "";
  const char quote = text[at + key.size() + 1];
  if (quote != '"' && quote != '\'') return "";
  const std::size_t end = text.find(quote, at + key.size() + 2);
  return end == std::string::npos ? "" : text.substr(at + key.size() + 2, end - at - key.size() - 2);
}

template <typename Result>
void check(const Result& r, const std::string& text) {
  for (const auto& e : r.errors) {
    if (e.field.empty() || e.constraint.empty()) violated("an error without its field or constraint", e.message());
  }
  if (!r.ok()) return;
  const RobotModel& model = *r.model;
  const int n = model.joint_count();
  JointVector q = JointVector::Zero(n), qdot = JointVector::Constant(n, 0.1);
  for (int i = 0; i < n; ++i) {
    const JointInfo& j = model.joints()[static_cast<std::size_t>(i)];
    if (std::isfinite(j.position_min) && std::isfinite(j.position_max)) q(i) = 0.5 * (j.position_min + j.position_max);
  }
  RobotData d = model.make_data();
  model.compute(q, qdot, d);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < a; ++b) {
      const double x = d.H(a, b), y = d.H(b, a);
      if (std::isfinite(x) && std::isfinite(y) && std::abs(x - y) > 1e-9 * (1.0 + std::abs(x) + std::abs(y))) {
        violated("an accepted model's H is not symmetric", text);
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 65536) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
#if IMPCTL_FUZZ_FORMAT == 0
  kdl::KdlLoadOptions o;
  o.tip_link = last_attribute(text, "name");
  check(kdl::load_urdf_string(text, o, "robot.", "fuzz.urdf"), text);
#else
  // MuJoCo reads a file: one per process, rewritten for each input
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("impctl_fuzz_mjcf_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  mujoco::MujocoLoadOptions o;
  o.site = last_attribute(text, "name");
  check(mujoco::load_mjcf(path.string(), o, "robot."), text);
  std::filesystem::remove(path);
#endif
  return 0;
}
