#pragma once
// Affine families of real polynomials, p(t, z) = p0(z) + t dp(z), and where their roots cross a
// circle |z| = rho as t runs along a line. The sampled-data closed loops (sampled_loop.hpp) have
// characteristic polynomials of this form along any line in the space of model errors: the
// errors enter the controller's torque affinely and the torque enters the loop through one
// column (rank one), so det(zI - Phi0 - g k(eps)^T) = det(zI - Phi0) - k(eps)^T adj(zI - Phi0) g
// is affine in eps.
//
// Crossings. A root of p(t) lies on the unit circle at z = e^{i theta} iff p0(z) + t dp(z) = 0,
// which for real t needs
//
//   g(theta) = Im(p0(z) conj(dp(z))) = sum_{m=1..n} s_m sin(m theta) = sin(theta) sum_m s_m U_{m-1}(cos theta)
//
// (U: Chebyshev polynomials of the second kind): theta = 0, theta = pi (z = +-1), or a real root
// x = cos(theta) in [-1, 1] of a polynomial of degree n - 1, and then t = -p0(z) / dp(z). The
// circle of radius rho is the unit circle of p(rho w) / rho^n.
//
// Coefficients are stored lowest degree first: c(0) + c(1) z + ... + c(n) z^n.

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace impctl::analysis1d {

/// Coefficients of prod_i (z - roots_i), lowest degree first; real parts (the roots are taken to
/// come in conjugate pairs).
Eigen::VectorXd poly_from_roots(const Eigen::VectorXcd& roots);

/// The roots of a polynomial (lowest degree first, leading coefficient non-zero), by the
/// eigenvalues of its companion matrix.
Eigen::VectorXcd poly_roots(const Eigen::VectorXd& coefficients);

/// p(z), lowest degree first.
std::complex<double> poly_value(const Eigen::VectorXd& coefficients, std::complex<double> z);

struct CircleCrossing {
  double t = 0.0;               ///< the family's parameter
  std::complex<double> z;       ///< the root on the circle there (imaginary part >= 0)
};

struct CrossingSearch {
  std::vector<CircleCrossing> crossings;  ///< every t (ascending) at which a root lies on the circle
  /// p0 and dp share a root on the circle: a root stays on it for every t (no strict stability anywhere)
  bool degenerate = false;
};

/// Every real t at which p0 + t dp has a root on |z| = radius. p0 is monic of degree n >= 1; dp
/// has degree < n (the family stays monic). Candidates whose residual |p(t, z)| exceeds
/// `residual_tol` (relative to the coefficients' size) are dropped.
CrossingSearch circle_crossings(const Eigen::VectorXd& p0, const Eigen::VectorXd& dp, double radius,
                                double residual_tol = 1e-8);

/// Whether the segment (1 - t) p0 + t p1, t in [0, 1], keeps every root inside |z| < radius,
/// given that p0 does: it does iff no root reaches the circle on the way (roots move continuously
/// and the degree is constant). p0, p1 monic of the same degree.
struct SegmentCheck {
  bool stays_inside = false;
  bool degenerate = false;        ///< p0 / dp real all around the circle: not decided (reported as leaving)
  std::vector<double> crossings;  ///< every t in [0, 1] where a root is on the circle, ascending
};
SegmentCheck segment_stays_inside(const Eigen::VectorXd& p0, const Eigen::VectorXd& p1, double radius);

/// The largest root modulus of the polynomial.
double spectral_radius(const Eigen::VectorXd& coefficients);

}  // namespace impctl::analysis1d
