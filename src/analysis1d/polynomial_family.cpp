#include "impctl/analysis1d/polynomial_family.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace impctl::analysis1d {

Eigen::VectorXd poly_from_roots(const Eigen::VectorXcd& roots) {
  Eigen::VectorXcd c = Eigen::VectorXcd::Ones(1);
  for (Eigen::Index i = 0; i < roots.size(); ++i) {
    // c(z) (z - r): shift up one degree, subtract r c
    Eigen::VectorXcd next = Eigen::VectorXcd::Zero(c.size() + 1);
    next.tail(c.size()) = c;
    next.head(c.size()) -= roots(i) * c;
    c = next;
  }
  return c.real();
}

Eigen::VectorXcd poly_roots(const Eigen::VectorXd& coefficients) {
  const Eigen::Index n = coefficients.size() - 1;
  if (n < 1) return Eigen::VectorXcd(0);
  // companion matrix of the monic z^n + sum_j (c_j / c_n) z^j: ones below the diagonal, the
  // negated coefficients in the last column
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  companion.diagonal(-1).setOnes();
  companion.col(n - 1) = -coefficients.head(n) / coefficients(n);
  return Eigen::EigenSolver<Eigen::MatrixXd>(companion, false).eigenvalues();
}

std::complex<double> poly_value(const Eigen::VectorXd& c, std::complex<double> z) {
  std::complex<double> v = 0.0;
  for (Eigen::Index j = c.size() - 1; j >= 0; --j) v = v * z + c(j);  // Horner
  return v;
}

double spectral_radius(const Eigen::VectorXd& coefficients) {
  const Eigen::VectorXcd r = poly_roots(coefficients);
  return r.size() ? r.cwiseAbs().maxCoeff() : 0.0;
}

namespace {
// h(x) = sum_{m=1..n} s_m U_{m-1}(x) in the monomial basis, lowest degree first
Eigen::VectorXd chebyshev_u_sum(const Eigen::VectorXd& s) {
  const Eigen::Index n = s.size();  // s(m - 1) = s_m
  Eigen::VectorXd h = Eigen::VectorXd::Zero(std::max<Eigen::Index>(n, 1));
  Eigen::VectorXd u_prev = Eigen::VectorXd::Zero(n + 1), u = Eigen::VectorXd::Zero(n + 1);
  u(0) = 1.0;  // U_0 = 1
  for (Eigen::Index m = 1; m <= n; ++m) {
    h += s(m - 1) * u.head(h.size());
    // U_m = 2 x U_{m-1} - U_{m-2}
    Eigen::VectorXd next = -u_prev;
    next.tail(n) += 2.0 * u.head(n);
    u_prev = u;
    u = next;
  }
  return h;
}

// the real roots of h in [-1, 1] (and those a little off the real axis: a near-double root),
// polished by Newton's method
std::vector<double> real_roots_in_unit_interval(Eigen::VectorXd h) {
  std::vector<double> out;
  const double scale = h.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return out;
  Eigen::Index degree = h.size() - 1;
  while (degree > 0 && std::abs(h(degree)) <= 1e-13 * scale) --degree;
  h.conservativeResize(degree + 1);
  if (degree == 0) return out;
  const Eigen::VectorXcd roots = poly_roots(h);
  Eigen::VectorXd dh(degree);
  for (Eigen::Index j = 1; j <= degree; ++j) dh(j - 1) = static_cast<double>(j) * h(j);
  for (Eigen::Index i = 0; i < roots.size(); ++i) {
    if (std::abs(roots(i).imag()) > 1e-3 * (1.0 + std::abs(roots(i).real()))) continue;
    double x = roots(i).real();
    if (x < -1.0 - 1e-6 || x > 1.0 + 1e-6) continue;
    for (int k = 0; k < 3; ++k) {
      const double slope = poly_value(dh, x).real();
      if (slope == 0.0) break;
      const double next = x - poly_value(h, x).real() / slope;
      if (!std::isfinite(next) || std::abs(next - x) > 1e-3) break;
      x = next;
    }
    out.push_back(std::clamp(x, -1.0, 1.0));
  }
  return out;
}
}  // namespace

CrossingSearch circle_crossings(const Eigen::VectorXd& p0, const Eigen::VectorXd& dp, double radius,
                                double residual_tol) {
  CrossingSearch out;
  const Eigen::Index n = p0.size() - 1;
  // the unit circle of p(radius w) / radius^n: a_j = p0_j radius^(j - n), b_j likewise
  Eigen::VectorXd a = p0, b = Eigen::VectorXd::Zero(n + 1);
  b.head(std::min<Eigen::Index>(dp.size(), n + 1)) = dp.head(std::min<Eigen::Index>(dp.size(), n + 1));
  for (Eigen::Index j = 0; j <= n; ++j) {
    const double scale = std::pow(radius, static_cast<double>(j - n));
    a(j) *= scale;
    b(j) *= scale;
  }
  const double size_a = a.cwiseAbs().sum(), size_b = b.cwiseAbs().sum();
  if (!(size_b > 0.0)) return out;  // p does not depend on t

  // Im(p0(z) conj(dp(z))) = sum_m s_m sin(m theta), s_m = sum_{j-k=m} a_j b_k - sum_{k-j=m} a_j b_k
  Eigen::VectorXd s = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j <= n; ++j) {
    for (Eigen::Index k = 0; k <= n; ++k) {
      if (j > k) s(j - k - 1) += a(j) * b(k);
      if (k > j) s(k - j - 1) -= a(j) * b(k);
    }
  }
  const bool aligned = s.cwiseAbs().maxCoeff() <= 1e-13 * size_a * size_b;
  std::vector<double> xs = aligned ? std::vector<double>{} : real_roots_in_unit_interval(chebyshev_u_sum(s));
  xs.push_back(1.0);   // z = 1
  xs.push_back(-1.0);  // z = -1
  if (aligned) {
    // p0 / dp is real all around the circle: roots may sit on it for a whole range of t
    out.degenerate = true;
  }
  for (double x : xs) {
    const double theta = std::acos(x);
    const std::complex<double> w = std::polar(1.0, theta);
    const std::complex<double> pa = poly_value(a, w), pb = poly_value(b, w);
    if (std::abs(pb) <= 1e-14 * size_b) {
      if (std::abs(pa) <= 1e-12 * size_a) out.degenerate = true;  // a root on the circle for every t
      continue;
    }
    const double t = -(pa / pb).real();
    if (!std::isfinite(t)) continue;
    if (std::abs(pa + t * pb) > residual_tol * (size_a + std::abs(t) * size_b)) continue;
    out.crossings.push_back({t, radius * w});
  }
  std::sort(out.crossings.begin(), out.crossings.end(),
            [](const CircleCrossing& l, const CircleCrossing& r) { return l.t < r.t; });
  // the same crossing found twice (x = +-1 also a root of h)
  std::vector<CircleCrossing> unique;
  for (const auto& c : out.crossings) {
    if (!unique.empty() && std::abs(c.t - unique.back().t) <= 1e-12 * (1.0 + std::abs(c.t)) &&
        std::abs(c.z - unique.back().z) <= 1e-9 * radius) {
      continue;
    }
    unique.push_back(c);
  }
  out.crossings = std::move(unique);
  return out;
}

SegmentCheck segment_stays_inside(const Eigen::VectorXd& p0, const Eigen::VectorXd& p1, double radius) {
  SegmentCheck out;
  Eigen::VectorXd dp = p1 - p0;
  dp(dp.size() - 1) = 0.0;  // both monic
  const CrossingSearch found = circle_crossings(p0, dp, radius);
  if (found.degenerate) {
    out.degenerate = true;
    return out;
  }
  for (const CircleCrossing& c : found.crossings) {
    if (c.t >= 0.0 && c.t <= 1.0) out.crossings.push_back(c.t);
  }
  out.stays_inside = out.crossings.empty();
  return out;
}

}  // namespace impctl::analysis1d
