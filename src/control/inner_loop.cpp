#include "impctl/control/inner_loop.hpp"

#include "impctl/numeric/matrix_checks.hpp"

namespace impctl {

ParamErrors InnerLoopParams::validate(const std::string& prefix, int joints) const {
  ParamErrors errors;
  ParamChecker check(errors);
  const auto one = [&](const char* name, const JointMatrix& m) {
    if (m.rows() != joints || m.cols() != joints) {
      check.fail(prefix + name, std::to_string(m.rows()) + " x " + std::to_string(m.cols()),
                 "must be " + std::to_string(joints) + " x " + std::to_string(joints) + " (one row and column per joint)");
      return;
    }
    check_spsd(check, prefix + name, m);
  };
  one("p_gain", p_gain);
  one("d_gain", d_gain);
  return errors;
}

}  // namespace impctl
