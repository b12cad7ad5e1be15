#include "impctl/analysis1d/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

namespace impctl::analysis1d {

ParamErrors validate(const AccuracySettings& s) {
  ParamErrors errors;
  ParamChecker check(errors);
  check.finite("accuracy.force_step", s.force_step, "N");
  check.finite("accuracy.x0_step", s.x0_step, "m");
  check.finite("accuracy.offset", s.offset, "m");
  check.positive("accuracy.duration", s.duration, "s");
  if (s.samples < 2 || s.samples > 1000000) {
    check.fail("accuracy.samples", std::to_string(s.samples), "must be an integer in [2, 1000000]");
  }
  return errors;
}

double pair_distance(const EigenPair& a, const EigenPair& b) {
  const double straight = std::max(std::abs(a.first - b.first), std::abs(a.second - b.second));
  const double crossed = std::max(std::abs(a.first - b.second), std::abs(a.second - b.first));
  return std::min(straight, crossed);
}

Eigen::Matrix<double, 4, Eigen::Dynamic> exact_response(const ClosedLoop& loop, const Eigen::Vector4d& x0,
                                                        const Eigen::Vector3d& v, double duration, int samples) {
  // augmented system d/dt [X; 1] = [A  B V; 0  0] [X; 1]
  Eigen::Matrix<double, 5, 5> z = Eigen::Matrix<double, 5, 5>::Zero();
  z.topLeftCorner<4, 4>() = loop.a;
  z.topRightCorner<4, 1>() = loop.b * v;
  Eigen::Matrix<double, 5, 1> start;
  start << x0, 1.0;

  Eigen::Matrix<double, 4, Eigen::Dynamic> states(4, samples);
  for (int k = 0; k < samples; ++k) {
    const double t = duration * static_cast<double>(k) / static_cast<double>(samples - 1);
    const Eigen::Matrix<double, 5, 5> e = (z * t).exp();
    states.col(k) = (e * start).head<4>();
  }
  return states;
}

Eigen::Matrix<double, 5, 5> held_input_step(const ClosedLoop& loop, const Eigen::Vector3d& v, double h) {
  Eigen::Matrix<double, 5, 5> z = Eigen::Matrix<double, 5, 5>::Zero();
  z.topLeftCorner<4, 4>() = loop.a;
  z.topRightCorner<4, 1>() = loop.b * v;
  return (z * h).exp();
}

TimeResponse time_response(const Params& p, Method method, ResponseKind kind, const AccuracySettings& s) {
  const ClosedLoop loop = compose_closed_loop(p, method);
  Eigen::Vector4d x0 = Eigen::Vector4d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 4, Eigen::Dynamic> states;
  Eigen::Matrix<double, 1, Eigen::Dynamic> reference;
  switch (kind) {
    case ResponseKind::kForceStep:
    case ResponseKind::kX0Step: {
      if (kind == ResponseKind::kForceStep) {
        v(2) = s.force_step;
      } else {
        v(0) = s.x0_step;
      }
      states = exact_response(loop, x0, v, s.duration, s.samples);
      reference = states.row(kXm);
      break;
    }
    case ResponseKind::kOffset: {
      x0(kXp) = s.offset;
      states = exact_response(loop, x0, v, s.duration, s.samples);
      // the model evolves independently of the plant: started at x_m = delta it is the
      // impedance's free response from the displaced position
      Eigen::Vector4d model_start = Eigen::Vector4d::Zero();
      model_start(kXm) = s.offset;
      reference = exact_response(loop, model_start, v, s.duration, s.samples).row(kXm);
      break;
    }
  }
  TimeResponse r;
  r.t.resize(static_cast<std::size_t>(s.samples));
  r.x_p.resize(r.t.size());
  r.x_ref.resize(r.t.size());
  for (int k = 0; k < s.samples; ++k) {
    const auto i = static_cast<std::size_t>(k);
    r.t[i] = s.duration * static_cast<double>(k) / static_cast<double>(s.samples - 1);
    r.x_p[i] = states(kXp, k);
    r.x_ref[i] = reference(k);
  }
  return r;
}

ResponseError response_error(const TimeResponse& r) {
  ResponseError e;
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    const double d = r.x_p[i] - r.x_ref[i];
    sum_sq += d * d;
    e.peak = std::max(e.peak, std::abs(d));
    e.reference_peak = std::max(e.reference_peak, std::abs(r.x_ref[i]));
  }
  e.rms = r.t.empty() ? 0.0 : std::sqrt(sum_sq / static_cast<double>(r.t.size()));
  return e;
}

Accuracy accuracy(const Params& p, Method method, const AccuracySettings& s) {
  const EigenAnalysis eig = analyze_eigenvalues(compose_closed_loop(p, method));
  Accuracy acc;
  acc.omega0_rel_error = (eig.controller.omega - eig.model.omega) / eig.model.omega;
  acc.zeta0_rel_error = (eig.controller.zeta - eig.model.zeta) / eig.model.zeta;
  acc.eigen_distance = pair_distance(eig.controller, eig.model);
  acc.eigen_distance_rel = acc.eigen_distance / eig.model.omega;
  acc.force_step = response_error(time_response(p, method, ResponseKind::kForceStep, s));
  acc.x0_step = response_error(time_response(p, method, ResponseKind::kX0Step, s));
  acc.offset = response_error(time_response(p, method, ResponseKind::kOffset, s));
  return acc;
}

}  // namespace impctl::analysis1d
