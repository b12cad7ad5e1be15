#pragma once
// Closed forms of the paper's Tables 1 and 2 (corrected where the paper is wrong: see
// docs/paper-errata.md). They are derived by hand, independently of compose_closed_loop(),
// and the tests hold the two against each other.

#include <array>
#include <complex>

#include "impctl/analysis1d/eigen_analysis.hpp"
#include "impctl/analysis1d/params.hpp"

namespace impctl::analysis1d {

/// The impedance model's pair (Eq. 9): s^2 + (B_m/M_m) s + K_m/M_m.
CharPoly2 model_poly(const MassSpringDamper& impedance);

/// Table 1: the controller pair without model errors.
///   DB-IC  omega_0^2 = omega_m^2,              2 zeta_0 omega_0 = 2 zeta_m omega_m
///   PB-IC  omega_0^2 = P_PB,                   2 zeta_0 omega_0 = D_PB
///   IM-IC  omega_0^2 = omega_m^2 c,            2 zeta_0 omega_0 = 2 zeta_m omega_m c - (P_IM - omega_m^2) Delta t
///          with c = 1 + Delta t (D_IM - 2 zeta_m omega_m)                        (explicit Euler)
///          and  c = 1 + Delta t (D_IM - 2 zeta_m omega_m) + Delta t^2 (P_IM - omega_m^2)  (semi-implicit Euler)
/// For the rk4 and exact predictors the IM-IC pair follows from the one-step map (Phi, Gamma):
///   omega_0^2 = -(k_x),  2 zeta_0 omega_0 = -(k_v), where a_cmd = k_x x_p + k_v xdot_p at V = 0.
CharPoly2 table1_poly(const Params& p, Method method);

/// Table 1's IM-IC row in zeta form, with the sign of the P term corrected:
///   zeta_0 = sqrt(c) [zeta_m - (P_IM - omega_m^2) Delta t / (2 omega_m c)]   (explicit Euler)
double table1_im_zeta(const Params& p);

/// Table 1's IM-IC row exactly as printed (zeta with "+ (P_IM - omega_m^2)"), for comparison.
CharPoly2 table1_im_as_printed(const Params& p);

/// Eq. 22 exactly as printed (its radicand ends in "- 1"), for comparison.
std::array<std::complex<double>, 2> eq22_as_printed(const Params& p);

/// Table 2, generalised to simultaneous errors. With the nominal pair s^2 + a1 s + a0 of any
/// method (Table 1), the controller pair under errors is
///   s^2 + [(1 + eps_M) a1 - (B_p/M_p) eps_B] s + [(1 + eps_M) a0 - (K_p/M_p) eps_K].
/// Each row of Table 2 is this with one error non-zero.
CharPoly2 table2_poly(const CharPoly2& nominal, const MassSpringDamper& plant, const ModelErrors& errors);

/// Table 2's rows in the paper's zeta / omega^2 form (each error alone).
struct ZetaOmegaSq {
  double zeta = 0.0;
  double omega_sq = 0.0;
};
ZetaOmegaSq table2_mass_row(double zeta0, double omega0, double eps_m);
ZetaOmegaSq table2_damping_row(double zeta0, double omega0, double zeta_p, double omega_p, double eps_b);
ZetaOmegaSq table2_stiffness_row(double zeta0, double omega0, double omega_p, double eps_k);

}  // namespace impctl::analysis1d
