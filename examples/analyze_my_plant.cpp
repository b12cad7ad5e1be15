// The 1-D accuracy/robustness analysis of your own plant, impedance and gains, in C++.
//   build/release/examples/analyze_my_plant
#include <cstdio>

#include "impctl/analysis1d/analysis.hpp"

int main() {
  using namespace impctl;
  using namespace impctl::analysis1d;

  // a lighter robot (2 kg, 200 N s/m, no stiffness of its own) asked to feel like 10 kg, 100 N s/m, 1000 N/m
  AnalysisConfig c;
  c.params.plant = MassSpringDamper{2.0, 200.0, 0.0};
  c.params.impedance = MassSpringDamper{10.0, 100.0, 1000.0};
  c.params.pb = pd_gains_from_settling_time(0.1, 0.7);  // Eq. 13's rule
  c.params.im = InnerLoopGains{13.0, 87.0};
  c.params.im_step = 0.001;  // a 1 kHz controller
  if (const ParamErrors errors = validate(c); !errors.empty()) {
    for (const auto& e : errors) std::fprintf(stderr, "%s\n", e.message().c_str());
    return 2;
  }

  const AnalysisReport report = analyze(c);
  std::printf("desired impedance: %.3f +- %.3fi\n", report.model.first.real(), report.model.first.imag());
  for (const MethodReport& m : report.methods) {
    const StableInterval& b = m.robustness[1];
    std::printf("%s: pair %.3f +- %.3fi, stable for eps_B < %.4f, |dlambda| = %.3f 1/s\n",
                std::string(method_name(m.method)).c_str(), m.eigen.controller.first.real(),
                m.eigen.controller.first.imag(), b.upper, m.accuracy.eigen_distance);
  }
  return 0;
}
