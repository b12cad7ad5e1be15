#pragma once
// Eigenvalues of the three closed loops as one model error varies (the data of Fig. 2).

#include <vector>

#include "impctl/analysis1d/eigen_analysis.hpp"
#include "impctl/analysis1d/robustness.hpp"

namespace impctl::analysis1d {

/// `count` values evenly spaced over [start, stop], both ends included (count >= 1; count = 1
/// gives start).
std::vector<double> linspace(double start, double stop, int count);

struct SweepPoint {
  double value = 0.0;  ///< the swept error
  Method method = Method::kDynamicsBased;
  EigenAnalysis eigen;
};

/// For each value and each method: the loop with that error set on `axis` (the other errors as
/// in p.errors). Rows are ordered by value, then by method (DB, PB, IM).
std::vector<SweepPoint> sweep_error(const Params& p, ErrorAxis axis, const std::vector<double>& values);

}  // namespace impctl::analysis1d
