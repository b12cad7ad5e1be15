#pragma once
// Eigenvalues of a composed 1-D closed loop, split into the model's pair and the controller's.
//
// With a state-independent F_int the impedance model does not depend on the plant, so A is
// block triangular in the ordering (x_m, xdot_m | x_p, xdot_p): its eigenvalues are those of
// the model block (Eq. 9, independent of the control law and of model errors) and those of the
// plant block, "the pair that belongs to the controller" (Eqs. 10, 14, 15, 22, 24).

#include <array>
#include <complex>

#include "impctl/analysis1d/closed_loop.hpp"

namespace impctl::analysis1d {

/// s^2 + a1 s + a0: for a stable pair a1 = 2 zeta omega_0 > 0 and a0 = omega_0^2 > 0.
struct CharPoly2 {
  double a1 = 0.0;  ///< 2 zeta omega [1/s]
  double a0 = 0.0;  ///< omega^2 [1/s^2]
};

/// The roots of a CharPoly2 and their second-order description.
struct EigenPair {
  std::complex<double> first;   ///< imaginary part >= 0; for real roots, the larger one
  std::complex<double> second;  ///< conj(first) for complex roots; else the smaller real root
  double omega_sq = 0.0;        ///< omega_0^2 = first * second [1/s^2]; < 0 for a saddle
  double omega = 0.0;           ///< sqrt(omega_sq) [rad/s]; NaN when omega_sq < 0
  double zeta = 0.0;            ///< a1 / (2 omega); +-inf when omega = 0, NaN when omega_sq < 0
  double max_real = 0.0;        ///< the larger real part
};

EigenPair pair_from_poly(const CharPoly2& poly);

/// The characteristic polynomial of a 2 x 2 block [a b; c d].
CharPoly2 poly_of_block(const Eigen::Matrix2d& block);

struct EigenAnalysis {
  std::array<std::complex<double>, 4> eigenvalues;  ///< all four, general eigensolver; by real, then imaginary part, descending
  EigenPair model;                                  ///< the impedance model's pair (Eq. 9)
  EigenPair controller;                             ///< the pair that belongs to the controller
  CharPoly2 controller_poly;                        ///< its characteristic polynomial
  double max_real_part = 0.0;                       ///< over all four eigenvalues
  bool stable = false;                              ///< max_real_part < 0
};

/// Requires A to be block triangular as described above (true for every loop that
/// compose_closed_loop builds).
EigenAnalysis analyze_eigenvalues(const ClosedLoop& loop);

}  // namespace impctl::analysis1d
