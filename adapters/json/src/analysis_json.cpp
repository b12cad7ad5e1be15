#include "impctl/json/analysis_json.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "impctl/version.hpp"

namespace impctl::io {

std::string fixed(double value, int decimals) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

std::string pair_text(const std::complex<double>& first, const std::complex<double>& second, int decimals) {
  if (first.imag() != 0.0) {
    return fixed(first.real(), decimals) + " ± " + fixed(std::abs(first.imag()), decimals) + "i";
  }
  return fixed(first.real(), decimals) + ", " + fixed(second.real(), decimals);
}

nlohmann::json complex_json(const std::complex<double>& z) { return nlohmann::json::array({z.real(), z.imag()}); }

nlohmann::json to_json(const analysis1d::EigenPair& pair) {
  return {{"eigenvalues", {complex_json(pair.first), complex_json(pair.second)}},
          {"omega", pair.omega},
          {"omega_sq", pair.omega_sq},
          {"zeta", pair.zeta},
          {"max_real", pair.max_real}};
}

nlohmann::json to_json(const analysis1d::StableInterval& s) {
  return {{"nominal_stable", s.nominal_stable},
          {"lower", s.lower},
          {"upper", s.upper},
          {"lower_end", analysis1d::interval_end_key(s.lower_end)},
          {"upper_end", analysis1d::interval_end_key(s.upper_end)}};
}

nlohmann::json to_json(const analysis1d::AnalysisConfig& c) {
  const auto msd = [](const analysis1d::MassSpringDamper& m) {
    const auto so = analysis1d::to_second_order(m);
    return nlohmann::json{{"mass", m.mass},  {"damping", m.damping}, {"stiffness", m.stiffness},
                          {"zeta", so.zeta}, {"omega", so.omega},    {"gain", so.gain}};
  };
  const auto& p = c.params;
  return {{"plant", msd(p.plant)},
          {"impedance", msd(p.impedance)},
          {"pb", {{"p_gain", p.pb.p_gain}, {"d_gain", p.pb.d_gain}}},
          {"im",
           {{"p_gain", p.im.p_gain},
            {"d_gain", p.im.d_gain},
            {"integration_step", p.im_step},
            {"predictor", std::string(scheme_key(p.im_predictor))}}},
          {"errors", {{"eps_M", p.errors.eps_m}, {"eps_B", p.errors.eps_b}, {"eps_K", p.errors.eps_k}}},
          {"robustness",
           {{"range", {c.robustness.range_lower, c.robustness.range_upper}},
            {"direction", c.robustness.has_direction ? nlohmann::json{c.robustness.direction.eps_m, c.robustness.direction.eps_b,
                                                                      c.robustness.direction.eps_k}
                                                     : nlohmann::json()},
            {"tolerance", c.robustness.tolerance},
            {"scan_points", c.robustness.scan_points}}},
          {"accuracy",
           {{"force_step", c.accuracy.force_step},
            {"x0_step", c.accuracy.x0_step},
            {"offset", c.accuracy.offset},
            {"duration", c.accuracy.duration},
            {"samples", c.accuracy.samples}}}};
}

namespace {
nlohmann::json response_json(const analysis1d::ResponseError& e) {
  return {{"rms", e.rms}, {"peak", e.peak}, {"reference_peak", e.reference_peak}};
}
}  // namespace

nlohmann::json to_json(const analysis1d::AnalysisReport& report, const analysis1d::AnalysisConfig& config) {
  nlohmann::json methods = nlohmann::json::array();
  for (const auto& m : report.methods) {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& z : m.eigen.eigenvalues) all.push_back(complex_json(z));
    const double t1_omega = std::sqrt(m.table1.a0);
    methods.push_back({
        {"method", std::string(method_name(m.method))},
        {"key", std::string(method_key(m.method))},
        {"eigenvalues", all},
        {"controller", to_json(m.eigen.controller)},
        {"max_real_part", m.eigen.max_real_part},
        {"stable", m.eigen.stable},
        {"table1", {{"omega0", t1_omega}, {"zeta0", m.table1.a1 / (2.0 * t1_omega)}}},
        {"robustness",
         {{"eps_M", to_json(m.robustness[0])}, {"eps_B", to_json(m.robustness[1])}, {"eps_K", to_json(m.robustness[2])}}},
        {"robustness_check",
         {{"eps_M", to_json(m.robustness_check[0])},
          {"eps_B", to_json(m.robustness_check[1])},
          {"eps_K", to_json(m.robustness_check[2])}}},
        {"accuracy",
         {{"omega0_rel_error", m.accuracy.omega0_rel_error},
          {"zeta0_rel_error", m.accuracy.zeta0_rel_error},
          {"eigen_distance", m.accuracy.eigen_distance},
          {"eigen_distance_rel", m.accuracy.eigen_distance_rel},
          {"force_step", response_json(m.accuracy.force_step)},
          {"x0_step", response_json(m.accuracy.x0_step)},
          {"offset", response_json(m.accuracy.offset)}}},
    });
    nlohmann::json a = nlohmann::json::array();
    for (int i = 0; i < 4; ++i) a.push_back({m.loop.a(i, 0), m.loop.a(i, 1), m.loop.a(i, 2), m.loop.a(i, 3)});
    nlohmann::json b = nlohmann::json::array();
    for (int i = 0; i < 4; ++i) b.push_back({m.loop.b(i, 0), m.loop.b(i, 1), m.loop.b(i, 2)});
    if (config.robustness.has_direction) methods.back()["robustness"]["direction"] = to_json(m.along_direction);
    methods.back()["A"] = a;
    methods.back()["B"] = b;
  }
  return {{"impctl", version_json()},
          {"schema", "impctl.analyze/1"},
          {"config", to_json(config)},
          {"model", to_json(report.model)},
          {"methods", methods}};
}

nlohmann::json version_json() { return {{"version", kVersion}, {"commit", kGitCommit}}; }

nlohmann::json to_json(const RunMetrics& m) {
  return {{"rms_impedance_error", m.rms_impedance_error},
          {"peak_impedance_error", m.peak_impedance_error},
          {"rms_orientation_error", m.rms_orientation_error},
          {"peak_orientation_error", m.peak_orientation_error},
          {"contact_losses", m.contact_losses},
          {"max_phase_contact_losses", m.max_phase_contact_losses},
          {"first_contact_loss_at", m.contact_losses > 0 ? nlohmann::json(m.first_contact_loss_at) : nlohmann::json()},
          {"min_force_after_impact", m.min_force_after_impact},
          {"time_out_of_contact", m.time_out_of_contact},
          {"peak_force", m.peak_force},
          {"steady_force", m.steady_force},
          {"model_peak_force", m.ideal_peak_force},
          {"model_steady_force", m.ideal_steady_force},
          {"model_contact_losses", m.ideal_contact_losses},
          {"model_contact_time", m.ideal_contact_time},
          {"time_out_of_model_contact", m.time_out_of_ideal_contact},
          {"diverged", m.diverged},
          {"diverged_at", m.diverged ? nlohmann::json(m.diverged_at) : nlohmann::json()},
          {"status", m.status},
          {"jacobian", {{"near_singular_cycles", m.near_singular_cycles}, {"min_sigma", m.min_jacobian_sigma}}},
          {"ik", {{"mean_iterations", m.mean_ik_iterations}, {"max_iterations", m.max_ik_iterations},
                  {"failed_cycles", m.ik_failed_cycles}}},
          {"guard",
           {{"fault", m.fault},
            {"fault_at", m.fault != "none" ? nlohmann::json(m.fault_at) : nlohmann::json()},
            {"held_cycles", m.held_cycles},
            {"torque_limited_cycles", m.torque_limited_cycles},
            {"rate_limited_cycles", m.rate_limited_cycles},
            {"peak_torque", m.peak_torque},
            {"peak_torque_rate", m.peak_torque_rate}}}};
}

}  // namespace impctl::io
