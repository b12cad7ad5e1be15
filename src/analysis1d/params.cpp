#include "impctl/analysis1d/params.hpp"

#include <cmath>
#include <limits>

namespace impctl::analysis1d {

SecondOrderForm to_second_order(const MassSpringDamper& msd) {
  SecondOrderForm form;
  form.gain = 1.0 / msd.mass;
  form.omega = std::sqrt(msd.stiffness / msd.mass);
  const double critical = 2.0 * std::sqrt(msd.stiffness * msd.mass);
  form.zeta = critical > 0.0 ? msd.damping / critical : std::numeric_limits<double>::infinity();
  return form;
}

MassSpringDamper from_second_order(const SecondOrderForm& form) {
  MassSpringDamper msd;
  msd.mass = 1.0 / form.gain;
  msd.stiffness = msd.mass * form.omega * form.omega;
  msd.damping = 2.0 * form.zeta * form.omega * msd.mass;
  return msd;
}

InnerLoopGains pd_gains_from_settling_time(double settling_time_s, double zeta) {
  const double omega = 4.6 / (zeta * settling_time_s);
  return InnerLoopGains{omega * omega, 2.0 * zeta * omega};
}

MassSpringDamper estimated_plant(const MassSpringDamper& plant, const ModelErrors& errors) {
  return MassSpringDamper{plant.mass * (1.0 + errors.eps_m), plant.damping * (1.0 + errors.eps_b),
                          plant.stiffness * (1.0 + errors.eps_k)};
}

Params paper_example() {
  Params p;
  p.plant = MassSpringDamper{7.5, 1400.0, 3500.0};
  p.impedance = MassSpringDamper{30.0, 350.0, 3500.0};
  p.pb = InnerLoopGains{4318.0, 92.0};  // Eq. 13 as printed (the rule gives 4318.37 and 92.00)
  p.im = InnerLoopGains{13.0, 87.0};    // Eq. 23
  p.im_step = 0.01;                     // Delta t = dt, as Sec. 4.2 recommends
  p.im_predictor = IntegrationScheme::kEuler;
  return p;
}

namespace {
void check_msd(ParamChecker& check, const std::string& section, const MassSpringDamper& msd) {
  check.positive(section + ".mass", msd.mass, "kg");
  check.nonnegative(section + ".damping", msd.damping, "N s/m");
  check.nonnegative(section + ".stiffness", msd.stiffness, "N/m");
}
}  // namespace

ParamErrors validate(const Params& p) {
  ParamErrors errors;
  ParamChecker check(errors);
  check_msd(check, "plant", p.plant);
  check_msd(check, "impedance", p.impedance);
  check.nonnegative("pb.p_gain", p.pb.p_gain, "1/s^2");
  check.nonnegative("pb.d_gain", p.pb.d_gain, "1/s");
  check.nonnegative("im.p_gain", p.im.p_gain, "1/s^2");
  check.nonnegative("im.d_gain", p.im.d_gain, "1/s");
  check.positive("im.integration_step", p.im_step, "s");
  check.greater_than("errors.eps_M", p.errors.eps_m, -1.0);
  check.finite("errors.eps_B", p.errors.eps_b);
  check.finite("errors.eps_K", p.errors.eps_k);
  return errors;
}

}  // namespace impctl::analysis1d
