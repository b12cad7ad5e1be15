#include "impctl/analysis1d/sweep.hpp"

namespace impctl::analysis1d {

std::vector<double> linspace(double start, double stop, int count) {
  std::vector<double> values;
  if (count <= 0) return values;
  values.reserve(static_cast<std::size_t>(count));
  if (count == 1) {
    values.push_back(start);
    return values;
  }
  for (int i = 0; i < count; ++i) {
    // interpolate from both ends so that the last value is exactly `stop`
    const double f = static_cast<double>(i) / static_cast<double>(count - 1);
    values.push_back(start * (1.0 - f) + stop * f);
  }
  return values;
}

std::vector<SweepPoint> sweep_error(const Params& p, ErrorAxis axis, const std::vector<double>& values) {
  std::vector<SweepPoint> rows;
  rows.reserve(values.size() * kAllMethods.size());
  for (double value : values) {
    ModelErrors errors = p.errors;
    switch (axis) {
      case ErrorAxis::kMass: errors.eps_m = value; break;
      case ErrorAxis::kDamping: errors.eps_b = value; break;
      case ErrorAxis::kStiffness: errors.eps_k = value; break;
    }
    for (Method m : kAllMethods) {
      rows.push_back(SweepPoint{value, m, analyze_eigenvalues(compose_closed_loop(p, m, errors))});
    }
  }
  return rows;
}

}  // namespace impctl::analysis1d
