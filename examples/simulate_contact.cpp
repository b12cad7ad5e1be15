// One run of the planar contact task, in C++: IM-IC with a double load, its metrics and a CSV.
//   build/release/examples/simulate_contact [out.csv]
#include <cstdio>
#include <fstream>

#include "impctl/sim/planar_scenario.hpp"

int main(int argc, char** argv) {
  using namespace impctl;
  PlanarScenario s = PlanarScenario::paper_nominal();  // Sec. 5 (configs/paper-2d-nominal.yaml)
  s.robot.end_mass = 8.0;                               // the true load; the controller believes 4 kg
  s.controller_model.end_mass = 4.0;
  if (const ParamErrors errors = s.validate(); !errors.empty()) {
    for (const auto& e : errors) std::fprintf(stderr, "%s\n", e.message().c_str());
    return 2;
  }
  const SimulationResult r = run_planar(s, Method::kInstantaneousModel);
  std::printf("IM-IC, double load: rms impedance error %.3f mm, contact losses %d, steady force %.1f N (model %.1f N)\n",
              1e3 * r.metrics.rms_impedance_error, r.metrics.contact_losses, r.metrics.steady_force,
              r.metrics.model_steady_force);
  if (argc > 1) {
    std::ofstream csv(argv[1]);
    csv << "t,x,y,x_model,y_model,Fx\n";
    for (const auto& p : r.samples) {
      csv << p.t << "," << p.x(0) << "," << p.x(1) << "," << p.x_model(0) << "," << p.x_model(1) << "," << p.force(0) << "\n";
    }
  }
  return 0;
}
