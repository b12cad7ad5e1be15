#include "impctl/json/paper_json.hpp"

#include <cmath>

#include "impctl/analysis1d/analysis.hpp"
#include "impctl/analysis1d/robustness.hpp"
#include "impctl/json/analysis_json.hpp"

namespace impctl::io {

using namespace impctl::analysis1d;

namespace {

// digits after the decimal point in a printed number ("-5.83" -> 2, "4318" -> 0)
int decimals_of(const std::string& printed) {
  const auto dot = printed.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
}

// the computed value rounds to the printed one
bool agrees(double computed, const std::string& printed) {
  const double value = std::stod(printed);
  const double half_unit = 0.5 * std::pow(10.0, -decimals_of(printed));
  return std::abs(computed - value) <= half_unit * (1.0 + 1e-9);
}

PaperRow scalar_row(std::string source, std::string quantity, const std::string& printed, double computed,
               std::string note = "") {
  const int d = std::max(decimals_of(printed) + 2, 2);
  return PaperRow{std::move(source), std::move(quantity), printed, fixed(computed, d), agrees(computed, printed), std::move(note)};
}

PaperRow pair_row(std::string source, std::string quantity, const std::string& printed_re, const std::string& printed_im,
             const std::complex<double>& computed, std::string note = "") {
  const std::string paper = printed_re + " ± " + printed_im + "i";
  const std::string mine = fixed(computed.real(), 3) + " ± " + fixed(std::abs(computed.imag()), 3) + "i";
  const bool ok = agrees(computed.real(), printed_re) && agrees(std::abs(computed.imag()), printed_im);
  return PaperRow{std::move(source), std::move(quantity), paper, mine, ok, std::move(note)};
}

PaperRow computed_row(std::string source, std::string quantity, const std::complex<double>& first,
                 const std::complex<double>& second, std::string note) {
  return PaperRow{std::move(source), std::move(quantity), "-", pair_text(first, second, 3), false, std::move(note)};
}

}  // namespace

std::vector<PaperRow> paper_rows() {
  const Params p = paper_example();
  std::vector<PaperRow> out;

  // Eqs. 11-12: the physical parameters reproduce the printed second-order form
  const SecondOrderForm plant = to_second_order(p.plant);
  const SecondOrderForm model = to_second_order(p.impedance);
  out.push_back(scalar_row("Eq. 11", "zeta_p", "4.3205", plant.zeta, "from M_p = 7.5 kg, B_p = 1400 N s/m, K_p = 3500 N/m"));
  out.push_back(scalar_row("Eq. 11", "omega_p [rad/s]", "21.6025", plant.omega));
  out.push_back(scalar_row("Eq. 11", "1/G_p [kg]", "7.5", 1.0 / plant.gain));
  out.push_back(scalar_row("Eq. 12", "zeta_m", "0.5401", model.zeta, "from M_m = 30 kg, B_m = 350 N s/m, K_m = 3500 N/m"));
  out.push_back(scalar_row("Eq. 12", "omega_m [rad/s]", "10.8012", model.omega));
  out.push_back(scalar_row("Eq. 12", "1/G_m [kg]", "30", 1.0 / model.gain));

  // Eq. 13: Ogata's rule with t_s = 0.1 s, zeta_PD = 0.7
  const InnerLoopGains rule = pd_gains_from_settling_time(0.1, 0.7);
  out.push_back(scalar_row("Eq. 13", "P_PB [1/s^2]", "4318", rule.p_gain, "omega_PD = 4.6 / (0.7 * 0.1 s)"));
  out.push_back(scalar_row("Eq. 13", "D_PB [1/s]", "92", rule.d_gain));

  // Eqs. 14, 15, 24: the nominal controller pairs, from the composed closed loops
  const auto pair_of = [&](const Params& q, Method m) {
    return analyze_eigenvalues(compose_closed_loop(q, m)).controller;
  };
  out.push_back(pair_row("Eq. 14", "lambda_DB-IC [1/s]", "-5.83", "9.1", pair_of(p, Method::kDynamicsBased).first));
  out.push_back(pair_row("Eq. 15", "lambda_PB-IC [1/s]", "-46", "46.9", pair_of(p, Method::kPositionBased).first));
  out.push_back(pair_row("Eq. 24", "lambda_IM-IC [1/s]", "-10.1", "9.8", pair_of(p, Method::kInstantaneousModel).first,
                         "explicit-Euler prediction, as in the Appendix (Eqs. 36-37); see docs/paper-errata.md"));
  for (auto scheme : {IntegrationScheme::kSemiImplicitEuler, IntegrationScheme::kRk4, IntegrationScheme::kExact}) {
    Params q = p;
    q.im_predictor = scheme;
    const EigenPair variant = pair_of(q, Method::kInstantaneousModel);
    out.push_back(computed_row("Eq. 24", "lambda_IM-IC [1/s]", variant.first, variant.second,
                               std::string("variant: ") + std::string(scheme_key(scheme)) + " prediction"));
  }
  const CharPoly2 printed_table1 = table1_im_as_printed(p);
  const EigenPair as_printed = pair_from_poly(printed_table1);
  out.push_back(computed_row("Eq. 24", "lambda_IM-IC [1/s]", as_printed.first, as_printed.second,
                             "variant: Table 1's IM-IC row as printed (sign of the P term)"));
  const auto eq22 = eq22_as_printed(p);
  out.push_back(computed_row("Eq. 24", "lambda_IM-IC [1/s]", eq22[0], eq22[1],
                             "variant: Eq. 22 as printed (radicand '- 1'; its roots are real)"));

  // Table 1: closed forms against the composed loops
  for (Method m : kAllMethods) {
    const CharPoly2 closed = table1_poly(p, m);
    const EigenPair numeric = analyze_eigenvalues(compose_closed_loop(p, m)).controller;
    const std::string name(method_name(m));
    PaperRow w = scalar_row("Table 1", name + " omega_0^2 [1/s^2]", fixed(closed.a0, 6), numeric.omega_sq,
                       "closed form (paper column) against the composed loop (impctl column)");
    PaperRow z = scalar_row("Table 1", name + " zeta_0", fixed(closed.a1 / (2.0 * std::sqrt(closed.a0)), 6), numeric.zeta,
                       m == Method::kInstantaneousModel ? "with the sign of the P term corrected" : "");
    out.push_back(w);
    out.push_back(z);
  }

  // the qualitative claims of Sec. 3.5 / Fig. 2 and Sec. 4.3
  const RobustnessSettings range;
  const double db_b = stable_interval(p, Method::kDynamicsBased, ErrorAxis::kDamping, range).upper;
  const double im_b = stable_interval(p, Method::kInstantaneousModel, ErrorAxis::kDamping, range).upper;
  const double pb_b = stable_interval(p, Method::kPositionBased, ErrorAxis::kDamping, range).upper;
  out.push_back(PaperRow{"Fig. 2", "eps_B stability limit", "DB < IM < PB",
                    fixed(db_b, 4) + " < " + fixed(im_b, 4) + " < " + fixed(pb_b, 4), db_b < im_b && im_b < pb_b,
                    "DB-IC loses stability at the smallest damping error, PB-IC at the largest"});
  const AccuracySettings acc;
  const double db_d = accuracy(p, Method::kDynamicsBased, acc).eigen_distance;
  const double im_d = accuracy(p, Method::kInstantaneousModel, acc).eigen_distance;
  const double pb_d = accuracy(p, Method::kPositionBased, acc).eigen_distance;
  out.push_back(PaperRow{"Sec. 4.3", "|lambda_0 - lambda_m| [1/s]", "DB < IM < PB",
                    fixed(db_d, 3) + " < " + fixed(im_d, 3) + " < " + fixed(pb_d, 3), db_d < im_d && im_d < pb_d,
                    "IM-IC's pair lies between DB-IC's and PB-IC's, near DB-IC's"});
  return out;
}

nlohmann::json paper_json() {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : paper_rows()) {
    rows.push_back({{"source", r.source},
                    {"quantity", r.quantity},
                    {"paper", r.paper},
                    {"impctl", r.impctl},
                    {"agrees", r.paper == "-" ? nlohmann::json() : nlohmann::json(r.agrees)},
                    {"note", r.note}});
  }
  return {{"impctl", version_json()}, {"schema", "impctl.paper/1"}, {"rows", rows}};
}

}  // namespace impctl::io
