#include "impctl/robot/joint_info.hpp"

namespace impctl {

std::string joint_mismatch(const std::vector<JointInfo>& a, const std::string& a_name, const std::vector<JointInfo>& b,
                           const std::string& b_name) {
  if (a.size() != b.size()) {
    return std::to_string(a.size()) + " joints in " + a_name + " and " + std::to_string(b.size()) + " in " + b_name;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].name != b[i].name || a[i].type != b[i].type) {
      return "joint " + std::to_string(i + 1) + " is '" + a[i].name + "' (" + joint_type_name(a[i].type) + ") in " +
             a_name + " and '" + b[i].name + "' (" + joint_type_name(b[i].type) + ") in " + b_name;
    }
  }
  return "";
}

}  // namespace impctl
