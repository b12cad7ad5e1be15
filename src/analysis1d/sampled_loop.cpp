#include "impctl/analysis1d/sampled_loop.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "impctl/analysis1d/closed_loop.hpp"
#include "impctl/analysis1d/eigen_analysis.hpp"
#include "impctl/analysis1d/polynomial_family.hpp"

namespace impctl::analysis1d {

namespace {
using Row = Eigen::RowVectorXd;  // a linear form over [xi; V] (4 + d + 3)

Row unit(int size, int index) {
  Row r = Row::Zero(size);
  r(index) = 1.0;
  return r;
}

std::vector<int> controller_indices(int delay) {
  std::vector<int> idx{kXp, kVp};
  for (int i = 0; i < delay; ++i) idx.push_back(4 + i);
  return idx;
}

// the model block's two eigenvalues, in closed form (first: imaginary part >= 0)
EigenPair model_block_pair(const SampledLoop& loop) {
  Eigen::Matrix2d m;
  m << loop.phi(kXm, kXm), loop.phi(kXm, kVm), loop.phi(kVm, kXm), loop.phi(kVm, kVm);
  return pair_from_poly(poly_of_block(m));
}

bool model_block_stable(const SampledLoop& loop) {
  const EigenPair z = model_block_pair(loop);
  return std::max(std::abs(z.first), std::abs(z.second)) < 1.0;
}

}  // namespace

ParamErrors validate(const SampledSettings& s, const std::string& prefix) {
  ParamErrors errors;
  ParamChecker check(errors);
  if (check.positive(prefix + "period", s.period, "s") && s.period > 1.0) {
    check.fail(prefix + "period", format_number(s.period), "must be in (0, 1] [s]");
  }
  if (s.delay < 0 || s.delay > kMaxSampledDelay) {
    check.fail(prefix + "delay", std::to_string(s.delay),
               "must be an integer in [0, " + std::to_string(kMaxSampledDelay) + "] (whole samples)");
  }
  return errors;
}

SampledLoop compose_sampled_loop(const Params& p, Method method, const ModelErrors& errors, const SampledSettings& s) {
  const int d = s.delay;
  const int n = 4 + d;          // xi
  const int w = n + 3;          // [xi; V]
  const int x0 = n, v0 = n + 1, f = n + 2;
  const MassSpringDamper hat = estimated_plant(p.plant, errors);

  // the law's a_cmd over [X; V] (closed_loop.hpp), placed into [xi; V]
  const LinearForm a7 = acceleration_command(p, method);
  Row a_cmd = Row::Zero(w);
  a_cmd.head<4>() = a7.head<4>();
  a_cmd.tail<3>() = a7.tail<3>();
  // tau_k = K_hat x_p + B_hat xdot_p + M_hat a_cmd + F_int
  const Row tau = hat.stiffness * unit(w, kXp) + hat.damping * unit(w, kVp) + hat.mass * a_cmd + unit(w, f);
  // applied now: the oldest torque in flight, or this one
  const Row applied = d == 0 ? tau : unit(w, 4);

  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(n, w);
  // the plant over one period, exactly: M_p xddot = -B_p xdot - K_p x - F_int + tau, both held
  const MassSpringDamper& pl = p.plant;
  const DiscreteStep plant = discretize_second_order(Eigen::MatrixXd::Constant(1, 1, -pl.stiffness / pl.mass),
                                                     Eigen::MatrixXd::Constant(1, 1, -pl.damping / pl.mass),
                                                     (Eigen::MatrixXd(1, 2) << 1.0 / pl.mass, -1.0 / pl.mass).finished(),
                                                     s.period, IntegrationScheme::kExact);
  Eigen::MatrixXd plant_in(4, w);
  plant_in << unit(w, kXp), unit(w, kVp), applied, unit(w, f);
  const Eigen::MatrixXd plant_next = (Eigen::MatrixXd(2, 4) << plant.phi, plant.gamma).finished() * plant_in;
  rows.row(kXp) = plant_next.row(0);
  rows.row(kVp) = plant_next.row(1);

  // the model: PB-IC's own, stepped as the code steps it; else the ideal one, exactly
  const MassSpringDamper& m = p.impedance;
  const DiscreteStep model = discretize_second_order(
      Eigen::MatrixXd::Constant(1, 1, -m.stiffness / m.mass), Eigen::MatrixXd::Constant(1, 1, -m.damping / m.mass),
      (Eigen::MatrixXd(1, 3) << m.stiffness / m.mass, m.damping / m.mass, -1.0 / m.mass).finished(), s.period,
      method == Method::kPositionBased ? s.pb_scheme : IntegrationScheme::kExact);
  Eigen::MatrixXd model_in(5, w);
  model_in << unit(w, kXm), unit(w, kVm), unit(w, x0), unit(w, v0), unit(w, f);
  const Eigen::MatrixXd model_next = (Eigen::MatrixXd(2, 5) << model.phi, model.gamma).finished() * model_in;
  rows.row(kXm) = model_next.row(0);
  rows.row(kVm) = model_next.row(1);

  // the torques in flight move up one place; this cycle's joins at the back
  for (int i = 0; i + 1 < d; ++i) rows.row(4 + i) = unit(w, 4 + i + 1);
  if (d > 0) rows.row(4 + d - 1) = tau;

  SampledLoop loop;
  loop.phi = rows.leftCols(n);
  loop.gamma = rows.rightCols(3);
  loop.delay = d;
  loop.period = s.period;
  return loop;
}

Eigen::MatrixXd controller_block(const SampledLoop& loop) {
  const std::vector<int> idx = controller_indices(loop.delay);
  const auto k = static_cast<Eigen::Index>(idx.size());
  Eigen::MatrixXd b(k, k);
  for (Eigen::Index i = 0; i < k; ++i) {
    for (Eigen::Index j = 0; j < k; ++j) b(i, j) = loop.phi(idx[static_cast<std::size_t>(i)], idx[static_cast<std::size_t>(j)]);
  }
  return b;
}

Eigen::VectorXd controller_char_poly(const Params& p, Method method, const ModelErrors& errors,
                                     const SampledSettings& s) {
  // det(zI - B) at the n + 1 roots of unity, then the inverse DFT: interpolation on the unit
  // circle, perfectly conditioned, where expanding the eigenvalues' product is not (a near-multiple
  // eigenvalue loses half the digits)
  const Eigen::MatrixXd b = controller_block(compose_sampled_loop(p, method, errors, s));
  const Eigen::Index n = b.rows();
  const Eigen::Index points = n + 1;
  const double two_pi = 2.0 * std::acos(-1.0);
  Eigen::VectorXcd values(points);
  for (Eigen::Index k = 0; k < points; ++k) {
    const std::complex<double> z = std::polar(1.0, two_pi * static_cast<double>(k) / static_cast<double>(points));
    const Eigen::MatrixXcd m = z * Eigen::MatrixXcd::Identity(n, n) - b.cast<std::complex<double>>();
    values(k) = m.partialPivLu().determinant();
  }
  Eigen::VectorXd c(points);
  for (Eigen::Index j = 0; j < points; ++j) {
    std::complex<double> sum = 0.0;
    for (Eigen::Index k = 0; k < points; ++k) {
      sum += values(k) * std::polar(1.0, -two_pi * static_cast<double>(j * k) / static_cast<double>(points));
    }
    c(j) = sum.real() / static_cast<double>(points);
  }
  c(n) = 1.0;  // monic, exactly
  return c;
}

SampledEigenAnalysis analyze_sampled(const SampledLoop& loop) {
  SampledEigenAnalysis e;
  const EigenPair zm = model_block_pair(loop);
  e.model = {zm.first, zm.second};
  Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(controller_block(loop), false).eigenvalues();
  std::vector<std::complex<double>> sorted(z.data(), z.data() + z.size());
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    return std::abs(a) != std::abs(b) ? std::abs(a) > std::abs(b) : a.imag() > b.imag();
  });
  e.controller = Eigen::Map<Eigen::VectorXcd>(sorted.data(), static_cast<Eigen::Index>(sorted.size()));
  e.controller_s.resize(e.controller.size());
  for (Eigen::Index i = 0; i < e.controller.size(); ++i) e.controller_s(i) = std::log(e.controller(i)) / loop.period;
  for (int i = 0; i < 2; ++i) e.model_s[static_cast<std::size_t>(i)] = std::log(e.model[static_cast<std::size_t>(i)]) / loop.period;
  e.controller_radius = e.controller.size() ? std::abs(e.controller(0)) : 0.0;
  e.spectral_radius = std::max({e.controller_radius, std::abs(e.model[0]), std::abs(e.model[1])});
  e.stable = e.spectral_radius < 1.0;
  return e;
}

double sampled_pair_distance(const SampledEigenAnalysis& e, const EigenPair& model) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < e.controller_s.size(); ++i) {
    for (Eigen::Index j = 0; j < e.controller_s.size(); ++j) {
      if (i == j) continue;
      const double dist = std::max(std::abs(model.first - e.controller_s(i)), std::abs(model.second - e.controller_s(j)));
      if (std::isfinite(dist)) best = std::min(best, dist);
    }
  }
  return best;
}

StableInterval sampled_stable_interval_bisection(const Params& p, Method method, const SampledSettings& s,
                                                 const ModelErrors& direction, double t_lower, double t_upper,
                                                 double tolerance, int scan_points, double radius) {
  return stable_interval_search(p.errors, direction, t_lower, t_upper, tolerance, scan_points,
                                [&](const ModelErrors& e) {
                                  const SampledLoop loop = compose_sampled_loop(p, method, e, s);
                                  return model_block_stable(loop) && analyze_sampled(loop).controller_radius < radius;
                                });
}

StableInterval sampled_stable_interval(const Params& p, Method method, const SampledSettings& s,
                                       const ModelErrors& direction, double t_lower, double t_upper, double radius) {
  const ModelErrors& base = p.errors;
  const ErrorDomain dom = error_domain(base, direction, t_lower, t_upper);
  if (!(dom.lower <= 0.0 && 0.0 <= dom.upper)) return empty_stable_interval();
  const SampledLoop at0 = compose_sampled_loop(p, method, base, s);
  if (!model_block_stable(at0) || !(analyze_sampled(at0).controller_radius < radius)) return empty_stable_interval();
  // the characteristic polynomial along the line is p(t) = p(0) + t (p(1) - p(0)): affine
  const Eigen::VectorXd p0 = controller_char_poly(p, method, base, s);
  Eigen::VectorXd dp = controller_char_poly(p, method, along(base, direction, 1.0), s) - p0;
  dp(dp.size() - 1) = 0.0;  // both monic
  const CrossingSearch found = circle_crossings(p0, dp, radius);
  if (found.degenerate) {
    return sampled_stable_interval_bisection(p, method, s, direction, t_lower, t_upper, 1e-9, 2001, radius);
  }
  StableInterval out{true, dom.lower, dom.upper, dom.lower_open ? IntervalEnd::kDomain : IntervalEnd::kSearchRange,
                     dom.upper_open ? IntervalEnd::kDomain : IntervalEnd::kSearchRange};
  // a crossing at an open (domain) end belongs to the end: with eps_M = -1 the law is gone and
  // the plant's pair sits at z = 1, which is where the domain ends anyway
  constexpr double kAtTheEnd = 1e-9;
  for (const CircleCrossing& c : found.crossings) {
    if ((dom.lower_open && c.t <= dom.lower + kAtTheEnd) || (dom.upper_open && c.t >= dom.upper - kAtTheEnd)) continue;
    if (c.t > 0.0 && c.t < out.upper) {
      out.upper = c.t;
      out.upper_end = IntervalEnd::kStabilityLost;
    } else if (c.t < 0.0 && c.t > out.lower) {
      out.lower = c.t;
      out.lower_end = IntervalEnd::kStabilityLost;
    }
  }
  return out;
}

TimeResponse sampled_time_response(const Params& p, Method method, ResponseKind kind, const AccuracySettings& a,
                                   const SampledSettings& s) {
  const SampledLoop loop = compose_sampled_loop(p, method, p.errors, s);
  const int n = static_cast<int>(loop.phi.rows());
  const int steps = std::max(1, static_cast<int>(std::floor(a.duration / s.period + 1e-9)));
  Eigen::VectorXd xi = Eigen::VectorXd::Zero(n);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector4d ref_start = Eigen::Vector4d::Zero();
  switch (kind) {
    case ResponseKind::kForceStep: v(2) = a.force_step; break;
    case ResponseKind::kX0Step: v(0) = a.x0_step; break;
    case ResponseKind::kOffset:
      xi(kXp) = a.offset;
      ref_start(kXm) = a.offset;
      break;
  }
  // the ideal model at the samples, exactly (its row of any continuous loop)
  const Eigen::Matrix<double, 4, Eigen::Dynamic> ideal =
      exact_response(compose_closed_loop(p, method), ref_start, v, steps * s.period, steps + 1);
  TimeResponse r;
  for (int k = 0; k <= steps; ++k) {
    r.t.push_back(k * s.period);
    r.x_p.push_back(xi(kXp));
    r.x_ref.push_back(ideal(kXm, k));
    xi = loop.phi * xi + loop.gamma * v;
  }
  return r;
}

std::array<SampledMethodReport, 3> analyze_sampled(const Params& p, const RobustnessSettings& r, const SampledSettings& s) {
  std::array<SampledMethodReport, 3> out;
  const ModelErrors axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double bases[3] = {p.errors.eps_m, p.errors.eps_b, p.errors.eps_k};
  for (std::size_t k = 0; k < kAllMethods.size(); ++k) {
    SampledMethodReport& m = out[k];
    m.method = kAllMethods[k];
    m.eigen = analyze_sampled(compose_sampled_loop(p, m.method, p.errors, s));
    for (std::size_t i = 0; i < 3; ++i) {
      const double lo = r.range_lower - bases[i], hi = r.range_upper - bases[i];
      m.robustness[i] = sampled_stable_interval(p, m.method, s, axes[i], lo, hi);
      m.robustness_check[i] = sampled_stable_interval_bisection(p, m.method, s, axes[i], lo, hi, r.tolerance, r.scan_points);
      for (StableInterval* x : {&m.robustness[i], &m.robustness_check[i]}) {
        x->lower += bases[i];  // in units of the error (NaN stays NaN)
        x->upper += bases[i];
      }
    }
  }
  return out;
}

}  // namespace impctl::analysis1d
