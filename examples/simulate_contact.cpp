// One run of the planar contact task, in C++: IM-IC with a double load, its metrics and a CSV.
//   build/release/examples/simulate_contact [out.csv]
#include <cstdio>
#include <fstream>

#include "impctl/sim/robot_scenario.hpp"

int main(int argc, char** argv) {
  using namespace impctl;
  RobotScenario s = RobotScenario::paper_nominal();  // Sec. 5 (configs/paper-2d-nominal.yaml)
  PlanarTwoLinkParams heavy;                          // the paper's arm (Eq. 25)
  heavy.end_mass = 8.0;                               // the true load; the controllers believe 4 kg
  set_two_link_arms(s, heavy, PlanarTwoLinkParams{});
  if (const ParamErrors errors = s.validate(); !errors.empty()) {
    for (const auto& e : errors) std::fprintf(stderr, "%s\n", e.message().c_str());
    return 2;
  }
  const SimulationResult r = run_robot_scenario(s, Method::kInstantaneousModel);
  std::printf("IM-IC, double load: rms impedance error %.3f mm, contact losses %d, steady force %.1f N (model %.1f N)\n",
              1e3 * r.metrics.rms_impedance_error, r.metrics.contact_losses, r.metrics.steady_force,
              r.metrics.ideal_steady_force);
  if (argc > 1) {
    std::ofstream csv(argv[1]);
    csv << "t,x,y,x_model,y_model,Fx\n";
    for (const auto& p : r.samples) {
      csv << p.t << "," << p.x(0) << "," << p.x(1) << "," << p.x_ideal(0) << "," << p.x_ideal(1) << "," << p.force(0) << "\n";
    }
  }
  return 0;
}
