#include "impctl/analysis1d/eigen_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace impctl::analysis1d {

EigenPair pair_from_poly(const CharPoly2& poly) {
  EigenPair pair;
  const double half = -0.5 * poly.a1;
  const double disc = half * half - poly.a0;
  if (disc < 0.0) {
    const double imag = std::sqrt(-disc);
    pair.first = {half, imag};
    pair.second = {half, -imag};
  } else {
    // avoid cancellation: the root of larger magnitude first, then a0 / it
    const double root = std::sqrt(disc);
    const double big = half < 0.0 ? half - root : half + root;
    const double small = big != 0.0 ? poly.a0 / big : 0.0;
    pair.first = {std::max(big, small), 0.0};
    pair.second = {std::min(big, small), 0.0};
  }
  pair.omega_sq = poly.a0;
  pair.max_real = pair.first.real();
  if (poly.a0 >= 0.0) {
    pair.omega = std::sqrt(poly.a0) + 0.0;  // + 0.0: sqrt(-0.0) is -0.0
    pair.zeta = pair.omega > 0.0 ? poly.a1 / (2.0 * pair.omega)
                                 : std::copysign(std::numeric_limits<double>::infinity(), poly.a1);
  } else {
    pair.omega = std::numeric_limits<double>::quiet_NaN();
    pair.zeta = std::numeric_limits<double>::quiet_NaN();
  }
  return pair;
}

CharPoly2 poly_of_block(const Eigen::Matrix2d& block) {
  return CharPoly2{-block.trace(), block.determinant()};
}

EigenAnalysis analyze_eigenvalues(const ClosedLoop& loop) {
  EigenAnalysis result;
  const Eigen::Matrix4d& a = loop.a;

  Eigen::Matrix2d model_block;
  model_block << a(kXm, kXm), a(kXm, kVm), a(kVm, kXm), a(kVm, kVm);
  Eigen::Matrix2d plant_block;
  plant_block << a(kXp, kXp), a(kXp, kVp), a(kVp, kXp), a(kVp, kVp);

  result.model = pair_from_poly(poly_of_block(model_block));
  result.controller_poly = poly_of_block(plant_block);
  result.controller = pair_from_poly(result.controller_poly);

  Eigen::EigenSolver<Eigen::Matrix4d> solver(a, /*computeEigenvectors=*/false);
  const Eigen::Vector4cd values = solver.eigenvalues();
  result.max_real_part = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    result.eigenvalues[static_cast<std::size_t>(i)] = values(i);
    result.max_real_part = std::max(result.max_real_part, values(i).real());
  }
  // order: descending real part, then descending imaginary part (a stable, documented order)
  std::sort(result.eigenvalues.begin(), result.eigenvalues.end(),
            [](const std::complex<double>& l, const std::complex<double>& r) {
              if (l.real() != r.real()) return l.real() > r.real();
              return l.imag() > r.imag();
            });
  result.stable = result.max_real_part < 0.0;
  return result;
}

}  // namespace impctl::analysis1d
