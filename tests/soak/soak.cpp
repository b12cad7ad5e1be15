// The soak: one simulated hour (3.6 million control cycles at 1 kHz) of each method, guarded, on
// the paper's planar arm (configs/guarded-nominal.yaml) and on the Panda (configs/panda-wall.yaml,
// guard on), checking every cycle's output and the process's memory as it goes:
//   - every torque finite, within the guard's torque limit and its rate limit;
//   - the resident memory (/proc/self/statm) flat: after the first simulated minute it grows by
//     no more than 1 MiB to the end (a run streams its samples; nothing may accumulate).
// Opt-in (make soak; about 90 minutes of one core: 600 simulated seconds took 14), not part of
// make test. Prints one line per
// run and exits 1 if any check failed. --seconds S runs S simulated seconds instead of 3600.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "impctl/sim/robot_scenario.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "impctl/sim/sample_observer.hpp"
#include "impctl/yaml/scenario_config.hpp"

namespace {

using namespace impctl;

long resident_kib() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * (::sysconf(_SC_PAGESIZE) / 1024);
}

class SoakCheck final : public SampleObserver {
 public:
  SoakCheck(const GuardParams& limits, double period) : limits_(limits), period_(period) {}
  void on_sample(const SimulationSample& s) override {
    ++cycles_;
    const bool finite = s.tau.allFinite() && s.q.allFinite();
    bool within = finite;
    for (Eigen::Index i = 0; within && i < s.tau.size(); ++i) {
      within = std::abs(s.tau(i)) <= limits_.max_torque(i) * (1.0 + 1e-12);
      if (have_last_) within = within && std::abs(s.tau(i) - last_tau_(i)) <= limits_.max_torque_rate(i) * period_ * (1.0 + 1e-9);
    }
    if (!within) ++violations_;
    last_tau_ = s.tau;
    have_last_ = true;
    if (cycles_ == 1) rss_max_ = resident_kib();
    if (s.t >= next_minute_) {
      const long rss = resident_kib();
      if (next_minute_ == 60.0) rss_after_first_minute_ = rss;
      rss_max_ = std::max(rss_max_, rss);
      next_minute_ += 60.0;
    }
  }
  long cycles_ = 0, violations_ = 0;
  long rss_after_first_minute_ = -1, rss_max_ = 0;

 private:
  const GuardParams& limits_;
  double period_;
  JointVector last_tau_;
  bool have_last_ = false;
  double next_minute_ = 60.0;
};

bool report(const char* robot, Method m, const SimulationResult& r, const SoakCheck& c, double seconds) {
  const long growth = c.rss_after_first_minute_ < 0 ? 0 : c.rss_max_ - c.rss_after_first_minute_;
  const bool ok = !r.metrics.diverged && c.violations_ == 0 && growth <= 1024 && c.cycles_ > 0;
  std::printf("%-6s %-5s %9.0f s simulated  %9ld cycles  %ld outside the limits  memory %ld KiB after 1 min, "
              "at most %ld KiB (+%ld)  %s  %s\n",
              robot, method_key(m).data(), seconds, c.cycles_, c.violations_, c.rss_after_first_minute_, c.rss_max_,
              growth, r.metrics.status.c_str(), ok ? "ok" : "FAILED");
  std::fflush(stdout);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 3600.0;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (std::string(argv[a]) == "--seconds") seconds = std::atof(argv[a + 1]);
  }
  if (!(seconds > 0.0 && seconds <= 36000.0)) {
    std::fprintf(stderr, "impctl_soak: --seconds must be in (0, 36000]\n");
    return 2;
  }
  // the configs name their models relative to the source tree (models/panda.urdf)
  std::filesystem::current_path(IMPCTL_SOURCE_DIR);
  const std::vector<yaml::Override> longer = {{"simulation.duration", std::to_string(seconds)}};
  bool ok = true;
  const Method methods[] = {Method::kDynamicsBased, Method::kPositionBased, Method::kInstantaneousModel};

  const auto planar = yaml::ScenarioSource::from_file(IMPCTL_SOURCE_DIR "/configs/guarded-nominal.yaml").load(longer);
  if (!planar.ok()) {
    std::fprintf(stderr, "impctl_soak: %s\n", planar.errors.front().message().c_str());
    return 2;
  }
  const GuardParams planar_limits = scenario_guard_params(planar.scenario);
  for (Method m : methods) {
    SoakCheck check(planar_limits, planar.scenario.simulation.control_period);
    RunOptions o;
    o.keep_samples = false;
    o.observer = &check;
    const SimulationResult r = run_robot_scenario(planar.scenario, m, o);
    ok = report("planar", m, r, check, seconds) && ok;
  }

  const yaml::ScenarioLoadResult panda =
      yaml::ScenarioSource::from_file(IMPCTL_SOURCE_DIR "/configs/panda-wall.yaml").load(longer);
  if (!panda.ok()) {
    std::fprintf(stderr, "impctl_soak: %s\n", panda.errors.front().message().c_str());
    return 2;
  }
  for (Method m : methods) {
    SoakCheck check(panda.scenario.guard, panda.scenario.simulation.control_period);
    RunOptions o;
    o.keep_samples = false;
    o.observer = &check;
    const SimulationResult r = run_robot_scenario(panda.scenario, m, o);
    ok = report("panda", m, r, check, seconds) && ok;
  }
  return ok ? 0 : 1;
}
