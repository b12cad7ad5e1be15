#pragma once
// The whole 1-D analysis of one configuration: what `impctl analyze` prints.

#include <array>

#include "impctl/analysis1d/accuracy.hpp"
#include "impctl/analysis1d/closed_forms.hpp"
#include "impctl/analysis1d/robustness.hpp"

namespace impctl::analysis1d {

/// A configuration: the physics and gains (Params) and how to analyse them.
struct AnalysisConfig {
  Params params = paper_example();
  RobustnessSettings robustness;
  AccuracySettings accuracy;
};

/// Every problem of the configuration, including errors outside the robustness range.
ParamErrors validate(const AnalysisConfig& c);

/// Legal but likely unstable in discrete time (impctl/sampling.hpp): the impedance's omega_m
/// against IM-IC's step Delta t. Precondition: validate(c) is empty.
ParamErrors discrete_time_warnings(const AnalysisConfig& c);

struct MethodReport {
  Method method = Method::kDynamicsBased;
  ClosedLoop loop;
  EigenAnalysis eigen;
  CharPoly2 table1;                            ///< Table 1 closed form of the nominal pair
  std::array<StableInterval, 3> robustness;    ///< eps_M, eps_B, eps_K (closed form)
  std::array<StableInterval, 3> robustness_check;  ///< the same by scan and bisection (the independent check)
  StableInterval along_direction;              ///< t interval along robustness.direction, if set
  Accuracy accuracy;
};

struct AnalysisReport {
  EigenPair model;  ///< the impedance's pair (Eq. 9)
  std::array<MethodReport, 3> methods;  ///< DB-IC, PB-IC, IM-IC
};

/// Precondition: validate(c) is empty.
AnalysisReport analyze(const AnalysisConfig& c);

}  // namespace impctl::analysis1d
