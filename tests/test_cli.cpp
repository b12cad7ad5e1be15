// The impctl command line, run as a user runs it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tolerances.hpp"

namespace {

namespace fs = std::filesystem;
namespace test = impctl::test;

// the impctl under test: IMPCTL_CLI_UNDER_TEST when set (make test-tsan runs the threaded tests
// below against the ThreadSanitizer build's impctl), else this build's own
std::string cli_under_test() {
  const char* e = std::getenv("IMPCTL_CLI_UNDER_TEST");
  return e != nullptr && *e != '\0' ? std::string(e) : std::string(IMPCTL_CLI);
}

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("impctl_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun run(const std::string& args) {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string cmd = "cd '" IMPCTL_SOURCE_DIR "' && '" + cli_under_test() + "' " + args + " >'" + out.string() + "' 2>'" +
                            err.string() + "' </dev/null";
    const int raw = std::system(cmd.c_str());
    CliRun r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  // each case (args, field) exits 2 with its field on stderr and nothing on stdout
  template <typename Cases>
  void expect_refused(const Cases& cases) {
    for (const auto& c : cases) {
      const CliRun r = run(c.args);
      EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
      EXPECT_NE(r.err.find(c.field), std::string::npos) << c.args << "\n" << r.err;
      EXPECT_TRUE(r.out.empty()) << c.args;
    }
  }

  fs::path dir_;
};

TEST_F(Cli, AnalyzeJsonMatchesThePaperExample) {
  const CliRun r = run("analyze --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "impctl.analyze/1");
  ASSERT_EQ(j["methods"].size(), 3u);
  const auto& db = j["methods"][0];
  EXPECT_EQ(db["method"], "DB-IC");
  EXPECT_NEAR(db["controller"]["eigenvalues"][0][0].get<double>(), -5.8333333, test::kSevenDigitsTol);
  EXPECT_NEAR(db["controller"]["eigenvalues"][0][1].get<double>(), 9.0905934, test::kSevenDigitsTol);
  EXPECT_NEAR(db["robustness"]["eps_B"]["upper"].get<double>(), 0.0625, test::kRoundoffTol);
  EXPECT_EQ(db["robustness"]["eps_B"]["upper_end"], "stability_lost");
  EXPECT_EQ(db["robustness"]["eps_M"]["lower_end"], "domain");
  const auto& pb = j["methods"][1];
  EXPECT_NEAR(pb["controller"]["eigenvalues"][0][0].get<double>(), -46.0, test::kNumericAbsTol);
  EXPECT_EQ(pb["robustness"]["eps_K"]["upper_end"], "search_range");
  const auto& im = j["methods"][2];
  EXPECT_EQ(im["method"], "IM-IC");
  EXPECT_NEAR(im["controller"]["eigenvalues"][0][0].get<double>(), -10.746111, test::kSevenDigitsTol);
  EXPECT_EQ(im["eigenvalues"].size(), 4u);
  EXPECT_EQ(im["A"].size(), 4u);
  EXPECT_EQ(im["B"][3].size(), 3u);
  EXPECT_TRUE(im["stable"].get<bool>());
  EXPECT_GT(im["accuracy"]["eigen_distance"].get<double>(), 0.0);
  EXPECT_EQ(j["config"]["plant"]["mass"], 7.5);
  // the bisection check agrees with the closed form on every interval
  for (const auto& m : j["methods"]) {
    for (const char* axis : {"eps_M", "eps_B", "eps_K"}) {
      EXPECT_NEAR(m["robustness"][axis]["upper"].get<double>(), m["robustness_check"][axis]["upper"].get<double>(), 2e-9)
          << m["method"] << " " << axis;
      EXPECT_NEAR(m["robustness"][axis]["lower"].get<double>(), m["robustness_check"][axis]["lower"].get<double>(), 2e-9)
          << m["method"] << " " << axis;
      EXPECT_EQ(m["robustness"][axis]["upper_end"], m["robustness_check"][axis]["upper_end"]);
    }
  }
}

// analyze --robot: the plant's mass is the arm's apparent mass along the axis, 1 / (u^T J H^-1 J^T u),
// here by hand from the H and J that `impctl robot` prints (2 x 2: the closed forms' arm)
TEST_F(Cli, AnalyzeOnARealArmTakesItsApparentMass) {
  const CliRun robot = run("robot paper-two-link --at 0.3,1.2 --task x --json");
  ASSERT_EQ(robot.status, 0) << robot.err;
  const auto r = nlohmann::json::parse(robot.out);
  const double h00 = r["H"][0][0], h01 = r["H"][0][1], h11 = r["H"][1][1];
  const double j0 = r["J_WE"][0][0], j1 = r["J_WE"][0][1];
  const double det = h00 * h11 - h01 * h01;
  const double mobility = (j0 * (h11 * j0 - h01 * j1) + j1 * (-h01 * j0 + h00 * j1)) / det;  // j H^-1 j^T
  const CliRun a = run("analyze --robot paper-two-link --at 0.3,1.2 --axis x --json");
  ASSERT_EQ(a.status, 0) << a.err;
  const auto doc = nlohmann::json::parse(a.out);
  EXPECT_NEAR(doc["config"]["plant"]["mass"].get<double>(), 1.0 / mobility, 1e-12 / mobility);
  EXPECT_EQ(doc["config"]["plant"]["stiffness"].get<double>(), 3500.0);  // the config's, kept
  // the table says where the mass came from; a conflicting --set and a bad axis are named
  EXPECT_NE(run("analyze --robot paper-two-link --at 0.3,1.2").out.find("plant.mass = "), std::string::npos);
  const CliRun clash = run("analyze --robot paper-two-link --set plant.mass=3");
  EXPECT_EQ(clash.status, 2);
  EXPECT_NE(clash.err.find("--set plant.mass = 3"), std::string::npos) << clash.err;
  const CliRun axis = run("analyze --robot paper-two-link --axis x,y");
  EXPECT_EQ(axis.status, 2);
  EXPECT_NE(axis.err.find("--axis"), std::string::npos) << axis.err;
}

// impctl simulate on a 6-D scenario for any arm: a table with the orientation, exit 0; a bad
// key named, exit 2
TEST_F(Cli, SimulateAnyArm) {
  const CliRun ok = run("simulate configs/panda-wall.yaml --controller db --set simulation.duration=0.3");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("task x,y,z,rx,ry,rz"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("rms rot [mrad]"), std::string::npos) << ok.out;
  const CliRun bad = run("simulate configs/panda-wall.yaml --set impedance.mass=[1,2]");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("impedance.mass = [1, 2]: must be a 6 x 6 matrix"), std::string::npos) << bad.err;
  // a bad option beside a robot scenario: the option and the scenario's own errors, not the planar
  // loader's verdict on every key of a file that is not planar
  const CliRun both = run("simulate configs/panda-wall.yaml --plant kdl --set wall.stiffness=-1");
  EXPECT_EQ(both.status, 2);
  EXPECT_EQ(both.err, "impctl: error: --plant = 'kdl': must be builtin or mujoco\n"
                      "impctl: error: wall.stiffness = -1: must be a finite number > 0 [N/m]\n");
}

#ifndef IMPCTL_SANITIZED_BUILD  // the Panda's 4 s on MuJoCo: in the release build (PandaWallMetrics has the library's)
// issue 34's command: the nominal Panda, DB-IC alone on MuJoCo, leaves the wall on each ramp out
// (no loss) and presses with the springs in series in the hold; the heavy tool's rebounds are losses
TEST_F(Cli, ThePandasContactMetricsAreTheHolds) {
  const CliRun r = run("simulate configs/panda-wall.yaml --controller db --plant mujoco --set guard.enabled=false --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto m = nlohmann::json::parse(r.out)["runs"][0]["metrics"];
  EXPECT_EQ(m["status"], "ok");
  EXPECT_EQ(m["contact_losses"], 0);
  const double series = 2000.0 * 2.0e4 / (2000.0 + 2.0e4) * 0.01;  // K_m K_e / (K_m + K_e) x the depth
  EXPECT_NEAR(m["steady_force"].get<double>(), series, 0.01 * series);
  const CliRun heavy = run("simulate configs/panda-wall-heavy-tool.yaml --controller db --plant mujoco "
                           "--set guard.enabled=false --json");
  ASSERT_EQ(heavy.status, 0) << heavy.err;
  const auto h = nlohmann::json::parse(heavy.out)["runs"][0]["metrics"];
  EXPECT_EQ(h["contact_losses"], 2);
  EXPECT_EQ(h["model_contact_losses"], 0);
  EXPECT_GT(h["first_contact_loss_at"].get<double>(), 0.3);  // in the first hold, from 0.3 s
  EXPECT_LT(h["first_contact_loss_at"].get<double>(), 0.4);
}
#endif

// A run beyond its bounds is refused before it starts, naming the field and the estimate, exit 2:
// not std::bad_alloc after storing 1e8 samples, not hours of 4e9 plant steps (a run that keeps
// its samples is bounded by their memory too: SimulationRun.KeptSamplesAreBoundedByMemory)
TEST_F(Cli, SimulateRefusesARunBeyondItsBounds) {
  const CliRun long_run = run("simulate configs/paper-2d-nominal.yaml --set simulation.duration=1e5");
  EXPECT_EQ(long_run.status, 2) << long_run.err;
  EXPECT_NE(long_run.err.find("simulation.duration = 1e+05: makes 1e+09 plant steps"), std::string::npos) << long_run.err;
  EXPECT_NE(long_run.err.find("beyond simulation.max_plant_steps = 1e+08"), std::string::npos) << long_run.err;
  const CliRun fine_step = run("simulate configs/paper-2d-nominal.yaml --set simulation.plant_step=1e-9 "
                               "--set simulation.control_period=1e-3");
  EXPECT_EQ(fine_step.status, 2) << fine_step.err;
  EXPECT_NE(fine_step.err.find("simulation.plant_step = 1e-09: makes 4e+09 plant steps"), std::string::npos)
      << fine_step.err;
  EXPECT_TRUE(long_run.out.empty() && fine_step.out.empty());
  // the bound is configurable: raised, the same step is accepted (the run is not made: --print-config)
  const CliRun raised = run("simulate configs/paper-2d-nominal.yaml --set simulation.plant_step=1e-9 "
                            "--set simulation.max_plant_steps=1e10 --print-config");
  EXPECT_EQ(raised.status, 0) << raised.err;
  const CliRun panda = run("simulate configs/panda-wall.yaml --set simulation.duration=1e5");
  EXPECT_EQ(panda.status, 2) << panda.err;
  EXPECT_NE(panda.err.find("simulation.duration = 1e+05: makes"), std::string::npos) << panda.err;
}

TEST_F(Cli, DirectionInterval) {
  // along [1, 1, 0] DB-IC's damping coefficient is (1 + t) B_m/M_m - (B_p/M_p) t
  const CliRun r = run("analyze --json --set 'robustness.direction=[1, 1, 0]'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double bm = 350.0 / 30.0, bp = 1400.0 / 7.5;
  EXPECT_NEAR(j["methods"][0]["robustness"]["direction"]["upper"].get<double>(), bm / (bp - bm), test::kRoundoffTol);
  EXPECT_EQ(j["methods"][0]["robustness"]["direction"]["upper_end"], "stability_lost");
  const CliRun zero = run("analyze --set 'robustness.direction=[0, 0, 0]'");
  EXPECT_EQ(zero.status, 2);
  EXPECT_NE(zero.err.find("robustness.direction"), std::string::npos);
}

TEST_F(Cli, ConfigFileAndOverrides) {
  const CliRun base = run("analyze --json --config configs/paper-1d.yaml");
  const CliRun builtin = run("analyze --json");
  ASSERT_EQ(base.status, 0) << base.err;
  EXPECT_EQ(nlohmann::json::parse(base.out)["methods"], nlohmann::json::parse(builtin.out)["methods"]);
  const CliRun changed = run("analyze --json --set impedance.damping=400 --set errors.eps_M=0.5");
  ASSERT_EQ(changed.status, 0) << changed.err;
  const auto j = nlohmann::json::parse(changed.out);
  EXPECT_EQ(j["config"]["impedance"]["damping"], 400.0);
  EXPECT_EQ(j["config"]["errors"]["eps_M"], 0.5);
  // DB-IC's pair with eps_M: s^2 + 1.5 (B_m/M_m) s + 1.5 (K_m/M_m)
  EXPECT_NEAR(j["methods"][0]["controller"]["eigenvalues"][0][0].get<double>(), -1.5 * 400.0 / 30.0 / 2.0, test::kNumericAbsTol);
}

TEST_F(Cli, TableNamesEveryMethod) {
  const CliRun r = run("analyze");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* s : {"DB-IC", "PB-IC", "IM-IC", "-5.833 ± 9.091i", "-46.000 ± 46.925i", "0.0625)"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  }
}

TEST_F(Cli, SweepCsvHasHeaderAndRows) {
  const fs::path csv = dir_ / "fig2.csv";
  const CliRun r = run("analyze --sweep eps_B=-0.8:0.8:161 --csv '" + csv.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header,
            "eps_B,method,lambda1_re,lambda1_im,lambda2_re,lambda2_im,lambda3_re,lambda3_im,lambda4_re,lambda4_im,"
            "max_real,stable");
  int rows = 0;
  std::string line, last;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 161 * 3);
  EXPECT_EQ(last.rfind("0.8,IM-IC,", 0), 0u) << last;
  // a non-error key sweeps too
  const CliRun dt = run("analyze --sweep im.integration_step=0.001:0.01:4");
  ASSERT_EQ(dt.status, 0) << dt.err;
  EXPECT_EQ(std::count(dt.out.begin(), dt.out.end(), '\n'), 1 + 4 * 3);
}

TEST_F(Cli, PaperComparison) {
  const CliRun r = run("paper --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  int eq14 = 0, eq24 = 0;
  for (const auto& row : j["rows"]) {
    if (row["source"] == "Eq. 14") {
      EXPECT_TRUE(row["agrees"].get<bool>());
      ++eq14;
    }
    if (row["source"] == "Eq. 24" && row["paper"] != "-") {
      EXPECT_FALSE(row["agrees"].get<bool>());  // see docs/paper-errata.md
      ++eq24;
    }
  }
  EXPECT_EQ(eq14, 1);
  EXPECT_EQ(eq24, 1);
  int claims = 0;
  for (const auto& row : j["rows"]) {
    if (row["source"] == "Fig. 2" || row["source"] == "Sec. 4.3") {
      EXPECT_TRUE(row["agrees"].get<bool>()) << row["source"];
      ++claims;
    }
  }
  EXPECT_EQ(claims, 2);
}

struct BadCase {
  const char* args;
  const char* field;  // must appear in stderr
};

TEST_F(Cli, BadInputExitsTwoAndNamesTheField) {
  const fs::path yaml = dir_ / "bad.yaml";
  std::ofstream(yaml) << "plant: {mass: 1, damping: 1, stiffness: 1}\nimpedance: {mass: 1, damping: 1}\n"
                         "pb: {p_gain: 1, d_gain: 1}\nim: {p_gain: 1, d_gain: 1, integration_step: 0.01, sped: 2}\n";
  const std::string bad_yaml = "--config '" + yaml.string() + "'";
  const BadCase cases[] = {
      {"analyze --set plant.mass=0", "plant.mass = 0"},
      {"analyze --set plant.mass=-3", "plant.mass = -3"},
      {"analyze --set impedance.damping=-1", "impedance.damping = -1"},
      {"analyze --set plant.stiffness=-5", "plant.stiffness = -5"},
      {"analyze --set im.integration_step=0", "im.integration_step = 0"},
      {"analyze --set im.integration_step=-0.01", "im.integration_step = -0.01"},
      {"analyze --set pb.p_gain=inf", "pb.p_gain = inf"},
      {"analyze --set impedance.mass=nan", "impedance.mass = nan"},
      {"analyze --set impedance.mas=3", "did you mean impedance.mass?"},
      {"analyze --set noequals", "--set"},
      {"analyze --sweep eps_B=-0.8:0.8", "--sweep"},
      {"analyze --sweep eps_Q=0:1:3", "--sweep"},
      {"analyze --sweep plant.mass=-1:1:3", "plant.mass = -1"},
      {"analyze --frobnicate", "--frobnicate"},
      {"analyze --config /nonexistent.yaml", "--config"},
      {"analyze --csv out.csv", "--csv"},
      {"frobnicate", "frobnicate"},
  };
  expect_refused(cases);
  // a config with several problems: one line each
  const CliRun r = run("analyze " + bad_yaml);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("impedance.stiffness"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("im.sped"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
}

TEST_F(Cli, BadInputLeavesOutputFilesAlone) {
  const fs::path existing = dir_ / "existing.csv";
  std::ofstream(existing) << "precious\n";
  const fs::path fresh = dir_ / "fresh.csv";
  for (const std::string& bad : {std::string("--set plant.mass=-1"), std::string("--set plant.mas=1"),
                                 std::string("--sweep plant.mass=-1:1:3 --set x=1")}) {
    const std::string sweep = bad.find("--sweep") == std::string::npos ? " --sweep eps_B=0:0.1:3" : "";
    EXPECT_EQ(run("analyze " + bad + sweep + " --csv '" + existing.string() + "'").status, 2);
    EXPECT_EQ(run("analyze " + bad + sweep + " --csv '" + fresh.string() + "'").status, 2);
  }
  EXPECT_EQ(slurp(existing), "precious\n");
  EXPECT_FALSE(fs::exists(fresh));
  // an unwritable destination is reported (exit 3: an output could not be written), with
  // nothing left behind
  const CliRun r = run("analyze --sweep eps_B=0:0.1:3 --csv '" + (dir_ / "no" / "such" / "dir.csv").string() + "'");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("--csv"), std::string::npos);
  int leftovers = 0;
  for (const auto& e : fs::directory_iterator(dir_)) leftovers += e.path().string().find(".part-") != std::string::npos;
  EXPECT_EQ(leftovers, 0);
}

TEST_F(Cli, HelpDocumentsEveryOption) {
  const CliRun top = run("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.out.find("analyze"), std::string::npos);
  EXPECT_NE(top.out.find("paper"), std::string::npos);
  const CliRun a = run("analyze --help");
  EXPECT_EQ(a.status, 0);
  for (const char* opt : {"--config", "--set", "--json", "--sweep", "--csv", "--print-config"}) {
    EXPECT_NE(a.out.find(opt), std::string::npos) << opt;
  }
  EXPECT_NE(top.out.find("robot"), std::string::npos);
  EXPECT_NE(top.out.find("tune"), std::string::npos);
  const CliRun t = run("tune --help");
  EXPECT_EQ(t.status, 0);
  for (const char* opt : {"--uncertainty", "--method", "--sampled", "--period", "--delay", "--accuracy", "--min-damping",
                          "--max-radius", "--range", "--grid", "--pareto", "--json", "--csv", "--robot", "--axis",
                          "--spread", "--samples"}) {
    EXPECT_NE(t.out.find(opt), std::string::npos) << opt;
  }
  const CliRun r = run("robot --help");
  EXPECT_EQ(r.status, 0);
  for (const char* opt : {"--tip", "--site", "--base", "--at", "--task", "--gravity", "--armature", "--json"}) {
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  }
}

// each --help ends with the docs that explain what its command prints, and they exist
TEST_F(Cli, EachHelpNamesItsDocsAndTheyExist) {
  const std::vector<std::pair<std::string, std::string>> want = {
      {"", "README.md"},           {"analyze ", "docs/analysis-1d.md"}, {"simulate ", "docs/simulation.md"},
      {"sweep ", "docs/sweeps.md"}, {"tune ", "docs/tuning.md"},        {"paper ", "docs/paper-errata.md"},
      {"robot ", "docs/robots.md"}, {"parameters ", "docs/parameters.md"}};
  for (const auto& [command, page] : want) {
    const CliRun h = run(command + "--help");
    ASSERT_EQ(h.status, 0) << command;
    const std::size_t at = h.out.rfind("Docs: ");
    ASSERT_NE(at, std::string::npos) << command;
    const std::string line = h.out.substr(at, h.out.find('\n', at) - at);
    EXPECT_NE(line.find(page), std::string::npos) << command << line;
    for (std::size_t p = line.find_first_not_of(' ', 6); p < line.size();) {  // each path named
      const std::size_t end = line.find_first_of(" ,", p);
      const std::string name = line.substr(p, end - p);
      if (name.find(".md") != std::string::npos) {
        const std::string file = name.substr(0, name.find(".md") + 3);
        EXPECT_TRUE(fs::exists(fs::path(IMPCTL_SOURCE_DIR) / file)) << command << file;
      }
      if (end == std::string::npos) break;
      p = line.find_first_not_of(" ,", end);
    }
  }
}

// analyze --sampled: the sampled-data section, its exact intervals as the JSON gives them
TEST_F(Cli, AnalyzeSampled) {
  const CliRun r = run("analyze --sampled --period 0.01 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("sampled"));
  EXPECT_EQ(j["sampled"]["period"], 0.01);
  const auto& db = j["sampled"]["methods"]["DB-IC"];
  EXPECT_EQ(db["controller_z"].size(), 2u);
  EXPECT_TRUE(db["stable"].get<bool>());
  // sampling at 10 ms moves DB-IC's damping bound from 0.0625 (continuous) to 0.0765
  const double upper = db["robustness"]["eps_B"]["upper"];
  EXPECT_GT(upper, 0.0625);
  EXPECT_LT(upper, 0.08);
  const CliRun delayed = run("analyze --sampled --delay 2");
  ASSERT_EQ(delayed.status, 0) << delayed.err;
  EXPECT_NE(delayed.out.find("computation delay 2 samples"), std::string::npos) << delayed.out;
  const CliRun bad = run("analyze --sampled --period 0 --delay 99");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--period = 0"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("--delay = 99"), std::string::npos) << bad.err;
}

// impctl tune: a design per method with its proof, the same in JSON and CSV; bad input named
TEST_F(Cli, TuneFindsRobustDesignsAndNamesBadInput) {
  const std::string box = "--uncertainty eps_M=-0.3:0.3 --uncertainty eps_B=-0.1:0.2 --uncertainty eps_K=-0.5:0.5";
  const CliRun text = run("tune --grid 25 " + box);
  ASSERT_EQ(text.status, 0) << text.err;
  for (const char* word : {"DB-IC", "PB-IC", "IM-IC", "Routh", "box factor"}) {
    EXPECT_NE(text.out.find(word), std::string::npos) << word << "\n" << text.out;
  }
  const fs::path csv = dir_ / "designs.csv";
  const CliRun r = run("tune --sampled --grid 11 --json --csv '" + csv.string() + "' " + box);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "impctl.tune/1");
  ASSERT_EQ(j["designs"].size(), 3u);
  EXPECT_FALSE(j["designs"][0]["found"].get<bool>());  // DB-IC: not on this box
  for (int m : {1, 2}) {
    const auto& d = j["designs"][m];
    EXPECT_TRUE(d["found"].get<bool>()) << d;
    EXPECT_TRUE(d["proof"]["stable"].get<bool>());
    EXPECT_EQ(d["proof"]["argument"], "edges");
    EXPECT_EQ(d["proof"]["edges"], 12);
    EXPECT_GE(d["box_factor"].get<double>(), 1.0);
  }
  const std::string rows = slurp(csv);
  EXPECT_EQ(rows.rfind("method,found,p_gain,d_gain,integration_step,accuracy,box_factor\n", 0), 0u) << rows;
  EXPECT_NE(rows.find("IM-IC,1,"), std::string::npos) << rows;
  const CliRun pareto = run("tune --method pb --grid 11 --pareto 3 " + box);
  ASSERT_EQ(pareto.status, 0) << pareto.err;
  EXPECT_NE(pareto.out.find("Pareto front"), std::string::npos);
  const CliRun bad = run("tune --uncertainty eps_X=0:1 --uncertainty eps_B=0.3:0.1 --method xx --accuracy fast "
                         "--range P=0:10 --sampled --min-damping 0.5");
  EXPECT_EQ(bad.status, 2);
  for (const char* field : {"--uncertainty = 'eps_X=0:1'", "--uncertainty eps_B", "--method = 'xx'", "--accuracy = 'fast'",
                            "--range P", "--min-damping"}) {
    EXPECT_NE(bad.err.find(field), std::string::npos) << field << "\n" << bad.err;
  }
}

// impctl tune --robot: per axis, the arm's apparent mass over the region is the plant's mass and
// its range there the uncertainty on it; the mass at the centre is `impctl robot`'s Lambda
TEST_F(Cli, TuneOnARealArmTakesItsMassRangeAsTheUncertainty) {
  const CliRun robot = run("robot paper-two-link --at 0.3,1.2 --task x --json");
  ASSERT_EQ(robot.status, 0) << robot.err;
  const double lambda = nlohmann::json::parse(robot.out)["task"]["lambda"][0][0];
  // one configuration: the centre's mass, and the box as given
  const CliRun one = run("tune --robot paper-two-link --at 0.3,1.2 --axis x --samples 1 --uncertainty eps_M=-0.1:0.2 --json");
  ASSERT_EQ(one.status, 0) << one.err;
  const auto j1 = nlohmann::json::parse(one.out);
  ASSERT_EQ(j1["axes"].size(), 1u);
  EXPECT_NEAR(j1["axes"][0]["mass_nominal"].get<double>(), lambda, 1e-12 * lambda);
  EXPECT_NEAR(j1["axes"][0]["tune"]["box"]["eps_M"][0].get<double>(), -0.1, 1e-12);
  EXPECT_NEAR(j1["axes"][0]["tune"]["box"]["eps_M"][1].get<double>(), 0.2, 1e-12);
  // a region: the centre inside the range; eps_M spans m_nom / m_max - 1 .. m_nom / m_min - 1
  const CliRun region = run("tune --robot paper-two-link --at 0.3,1.2 --axis x,y --spread 0.3 --json");
  ASSERT_EQ(region.status, 0) << region.err;
  const auto j = nlohmann::json::parse(region.out);
  ASSERT_EQ(j["axes"].size(), 2u);
  const auto& x = j["axes"][0];
  const double lo = x["mass_min"], hi = x["mass_max"], nominal = x["mass_nominal"];
  EXPECT_LT(lo, lambda);
  EXPECT_GT(hi, lambda);
  EXPECT_NEAR(nominal, std::sqrt(lo * hi), 1e-12 * nominal);
  EXPECT_NEAR(x["tune"]["box"]["eps_M"][0].get<double>(), nominal / hi - 1.0, 1e-12);
  EXPECT_NEAR(x["tune"]["box"]["eps_M"][1].get<double>(), nominal / lo - 1.0, 1e-12);
  EXPECT_EQ(x["configurations"], 200);
  for (const auto& d : x["tune"]["designs"]) {
    if (d["found"].get<bool>()) {
      EXPECT_TRUE(d["proof"]["stable"].get<bool>()) << d;
    }
  }
  const CliRun bad = run("tune --robot paper-two-link --axis q --spread -1 --samples 0 --set plant.mass=3");
  EXPECT_EQ(bad.status, 2);
  for (const char* field : {"--axis = 'q'", "--spread = -1", "--samples = 0", "--set plant.mass = 3"}) {
    EXPECT_NE(bad.err.find(field), std::string::npos) << field << "\n" << bad.err;
  }
}

// tune --scenario: the contact task's 1-D loop along the wall's normal, tuned at its control
// period, validated by sweeping controller_model.inertia_scale over the box; and --along, the
// constant-mass view over the same run's configurations. Checks, each against another path:
// the apparent mass at the run's first configuration against impctl robot's Lambda; the range
// over the run the same through both commands (--scenario's and --along's: one apparent_mass,
// itself checked against task_space_inertia in ContactTuning and ApparentMass); the
// validation's rows byte for byte against the impctl sweep it prints.
TEST_F(Cli, TuneOnAScenarioIsValidatedByTheSweepItPrints) {
  // the paper's task, its first inside phase (0.1 to 1.1 s) and a tenth of a second after it
  const fs::path file = dir_ / "one-phase.yaml";
  {
    std::string text = slurp(fs::path(IMPCTL_SOURCE_DIR) / "configs/paper-2d-nominal.yaml");
    const std::string full = "duration: 4 ";
    ASSERT_NE(text.find(full), std::string::npos);
    text.replace(text.find(full), full.size(), "duration: 1.2 ");
    std::ofstream(file) << text;
  }
  const std::string scenario = "'" + file.string() + "'";
  const fs::path rows = dir_ / "validation.csv";
  const CliRun r = run("tune --scenario " + scenario + " --uncertainty eps_M=-0.5:1 --validate 3 --jobs 2 --json "
                       "--validation-csv '" + rows.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& sc = j["scenario"];
  EXPECT_EQ(sc["normal"], nlohmann::json({1.0, 0.0, 0.0}));
  EXPECT_EQ(sc["configurations"], 1201);
  const double lo = sc["mass_min"], hi = sc["mass_max"], nominal = sc["mass_nominal"];
  EXPECT_LT(lo, nominal);
  EXPECT_LT(nominal, hi);
  // the 1-D problem: the scenario's impedance along x, a frictionless plant, its control period
  const auto& t = j["tune"];
  EXPECT_EQ(j["problem"]["impedance"]["mass"], 100.0);
  EXPECT_EQ(j["problem"]["impedance"]["stiffness"], 62500.0);
  EXPECT_EQ(j["problem"]["plant"]["mass"], nominal);
  EXPECT_EQ(j["problem"]["plant"]["damping"], 0.0);
  EXPECT_EQ(j["problem"]["plant"]["stiffness"], 0.0);
  EXPECT_EQ(t["requirement"]["period"], 0.001);
  EXPECT_TRUE(t["requirement"]["sampled"].get<bool>());
  // the designs as keys: the tuned gains
  for (const auto& d : t["designs"]) {
    if (d["method"] == "PB-IC") {
      ASSERT_TRUE(d["found"].get<bool>());
      EXPECT_EQ(j["scenario_keys"]["pb.p_gain"].get<double>(), d["p_gain"].get<double>());
      EXPECT_EQ(j["scenario_keys"]["pb.d_gain"].get<double>(), d["d_gain"].get<double>());
    }
    if (d["method"] == "IM-IC") {
      ASSERT_TRUE(d["found"].get<bool>());
      EXPECT_EQ(j["scenario_keys"]["im.integration_step"].get<double>(), d["integration_step"].get<double>());
    }
  }
  // the validation: every run stable and in contact, its rows those of the sweep it names
  const auto& v = j["validation"];
  ASSERT_EQ(v["methods"].size(), 3u);
  for (const auto& m : v["methods"]) {
    EXPECT_EQ(m["runs"], 3) << m;
    EXPECT_EQ(m["stable"], 3) << m;
    EXPECT_EQ(m["passed"], 3) << m;
  }
  std::string command = v["command"];
  ASSERT_EQ(command.rfind("impctl sweep " + file.string() + " ", 0), 0u) << command;
  const fs::path again = dir_ / "again.csv";
  command = "sweep " + scenario + command.substr(std::string("impctl sweep ").size() + file.string().size());
  command = command.substr(0, command.rfind(" --csv ")) + " --csv '" + again.string() + "'";
  const CliRun sweep = run(command);
  ASSERT_EQ(sweep.status, 0) << command << "\n" << sweep.err;
  EXPECT_EQ(slurp(rows), slurp(again)) << command;
  // the grid is 1 + eps_M: the box's ends and its middle
  EXPECT_NE(slurp(rows).find("\n0,db,0.5,"), std::string::npos);
  EXPECT_NE(slurp(rows).find("\n1,db,1.25,"), std::string::npos);
  EXPECT_NE(slurp(rows).find("\n2,db,2,"), std::string::npos);

  // --along: the first configuration alone is the start pose, Lambda_xx there as impctl robot has it
  const CliRun first = run("tune --along " + scenario + " --samples 1 --axis x --json");
  ASSERT_EQ(first.status, 0) << first.err;
  const CliRun csv_run = run("simulate " + scenario + " --controller db --csv '" + (dir_ / "run.csv").string() + "'");
  ASSERT_EQ(csv_run.status, 0) << csv_run.err;
  std::ifstream run_csv(dir_ / "run.csv");
  std::string header, row;
  std::getline(run_csv, header);
  std::getline(run_csv, row);  // method,t,q_joint1,q_joint2,...
  std::istringstream cells(row);
  std::string method, time, q1, q2;
  std::getline(cells, method, ',');
  std::getline(cells, time, ',');
  std::getline(cells, q1, ',');
  std::getline(cells, q2, ',');
  const CliRun robot = run("robot paper-two-link --at " + q1 + "," + q2 + " --task x --json");
  ASSERT_EQ(robot.status, 0) << robot.err;
  const double lambda = nlohmann::json::parse(robot.out)["task"]["lambda"][0][0];
  EXPECT_NEAR(nlohmann::json::parse(first.out)["axes"][0]["mass_nominal"].get<double>(), lambda, 1e-9 * lambda);
  // every configuration: the same range as the scenario's own computation
  const CliRun all = run("tune --along " + scenario + " --samples 100000 --axis x --json");
  ASSERT_EQ(all.status, 0) << all.err;
  const auto all_json = nlohmann::json::parse(all.out);
  const auto& x = all_json["axes"][0];
  EXPECT_EQ(x["configurations"], 1201);
  EXPECT_NEAR(x["mass_min"].get<double>(), lo, 1e-12 * lo);
  EXPECT_NEAR(x["mass_max"].get<double>(), hi, 1e-12 * hi);

  // bad input, each named
  const CliRun bad = run("tune --scenario configs/paper-2d-nominal.yaml --uncertainty eps_B=0:0.1 --period 0.01 "
                         "--validate 1 --contact-tolerance 0 --config configs/paper-1d.yaml");
  EXPECT_EQ(bad.status, 2);
  for (const char* field : {"--uncertainty = 'eps_B=0:0.1': has no counterpart", "--period = 0.01", "--validate = 1",
                            "--contact-tolerance = 0", "--config = configs/paper-1d.yaml"}) {
    EXPECT_NE(bad.err.find(field), std::string::npos) << field << "\n" << bad.err;
  }
  const CliRun missing = run("tune --scenario configs/paper-2d-nominal.yaml");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("--uncertainty = (missing)"), std::string::npos) << missing.err;
  const CliRun coupled = run("tune --scenario configs/paper-2d-nominal.yaml --uncertainty eps_M=0:0.1 "
                             "--set 'impedance.mass=[[100, 10], [10, 100]]'");
  EXPECT_EQ(coupled.status, 2);
  EXPECT_NE(coupled.err.find("impedance.mass"), std::string::npos) << coupled.err;
}

// on a 7-joint arm in 6-D: the translation's impedance along the wall's normal, and the apparent
// mass's range over the run as --along computes it
TEST_F(Cli, TuneOnTheArmsScenarioTakesItsTranslationAlongTheNormal) {
  const fs::path file = dir_ / "short.yaml";
  {
    std::string text = slurp(fs::path(IMPCTL_SOURCE_DIR) / "configs/panda-wall.yaml");
    const std::string full = "duration: 4.0";
    ASSERT_NE(text.find(full), std::string::npos);
    text.replace(text.find(full), full.size(), "duration: 0.3");
    std::ofstream(file) << text;
  }
  const CliRun r = run("tune --scenario '" + file.string() + "' --uncertainty eps_M=-0.2:0.2 --validate 0 --method pb "
                       "--grid 9 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["problem"]["impedance"]["mass"], 5.0);
  EXPECT_EQ(j["problem"]["impedance"]["damping"], 300.0);
  EXPECT_EQ(j["problem"]["impedance"]["stiffness"], 2000.0);
  EXPECT_FALSE(j.contains("validation"));
  // the range over the run the same through --along (the arm with its 1 kg tool)
  const CliRun along = run("tune --along '" + file.string() + "' --samples 100000 --axis x --method pb --grid 9 --json");
  ASSERT_EQ(along.status, 0) << along.err;
  const auto along_json = nlohmann::json::parse(along.out);
  const auto& x = along_json["axes"][0];
  EXPECT_EQ(x["configurations"], j["scenario"]["configurations"]);
  EXPECT_NEAR(x["mass_min"].get<double>(), j["scenario"]["mass_min"].get<double>(), 1e-12 * x["mass_min"].get<double>());
  EXPECT_NEAR(x["mass_max"].get<double>(), j["scenario"]["mass_max"].get<double>(), 1e-12 * x["mass_max"].get<double>());
}

TEST_F(Cli, PrintConfigRoundTrips) {
  const CliRun printed = run("analyze --print-config --set impedance.damping=420");
  ASSERT_EQ(printed.status, 0) << printed.err;
  const fs::path yaml = dir_ / "printed.yaml";
  std::ofstream(yaml) << printed.out;
  const CliRun again = run("analyze --print-config --config '" + yaml.string() + "'");
  EXPECT_EQ(again.out, printed.out);
  EXPECT_NE(printed.out.find("damping: 420"), std::string::npos);
}

}  // namespace

namespace {

TEST_F(Cli, SimulateJsonAndCsv) {
  const fs::path csv = dir_ / "run.csv";
  const CliRun r = run("simulate configs/paper-2d-nominal.yaml --json --csv '" + csv.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "impctl.simulate/2");
  ASSERT_EQ(j["runs"].size(), 3u);
  for (const auto& run : j["runs"]) {
    EXPECT_EQ(run["metrics"]["contact_losses"], 0) << run["method"];
    EXPECT_NEAR(run["metrics"]["model_steady_force"].get<double>(), 62500.0 * 1e5 / 162500.0 * 0.005, 0.5);
    EXPECT_EQ(run["samples"], 4001);
  }
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "method,t,q_joint1,q_joint2,qdot_joint1,qdot_joint2,x,y,xdot,ydot,x_model,y_model,x0,y0,Fx,Fy,"
                    "tau_joint1,tau_joint2,ref_x,ref_y,in_contact,Fx_measured,Fy_measured,holding,fault");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 3 * 4001);
  // one controller, overridden
  const CliRun one = run("simulate configs/paper-2d-nominal.yaml --controller pb --set wall.stiffness=2e5 --json");
  ASSERT_EQ(one.status, 0) << one.err;
  const auto jo = nlohmann::json::parse(one.out);
  ASSERT_EQ(jo["runs"].size(), 1u);
  EXPECT_EQ(jo["runs"][0]["method"], "PB-IC");
  EXPECT_NE(jo["scenario_yaml"].get<std::string>().find("stiffness: 2e+05"), std::string::npos);
}

TEST_F(Cli, SimulateBadInputExitsTwoAndWritesNothing) {
  const fs::path existing = dir_ / "existing.csv";
  std::ofstream(existing) << "precious\n";
  const fs::path fresh = dir_ / "fresh.csv";
  const BadCase cases[] = {
      {"simulate configs/paper-2d-nominal.yaml --set wall.stifness=1", "did you mean wall.stiffness?"},
      {"simulate configs/paper-2d-nominal.yaml --set 'impedance.mass=[[1,2],[2,1]]'", "impedance.mass"},
      {"simulate configs/paper-2d-nominal.yaml --set simulation.control_period=0.00125", "simulation.control_period = 0.00125"},
      {"simulate configs/paper-2d-nominal.yaml --set start.x=[2,0]", "start.x = [2, 0]: must be reachable"},
      {"simulate configs/paper-2d-nominal.yaml --set task.x_outside=0.4", "task.x_outside = 0.4: is no longer a key: give start.x"},
      {"simulate configs/paper-2d-nominal.yaml --controller xx", "--controller = 'xx'"},
      {"simulate /nonexistent.yaml", "scenario = '/nonexistent.yaml'"},
      {"simulate", "scenario"},
      {"simulate configs/guarded-nominal.yaml --set fault.kind=nan", "fault.kind = nan"},
      // found by fuzzing: a YAML complex key ("? [a, b]") made yaml-cpp throw (exit 1)
      {"simulate tests/fuzz/corpus/config/regression-complex-key.yaml", "robot = [a, b]: a key must be a plain key name"},
      {"simulate configs/guarded-nominal.yaml --set guard.max_torque=[1,-1]", "guard.max_torque[2] = -1"},
      {"simulate configs/guarded-nominal.yaml --set guard.period_tolerance=0.5", "guard.period_tolerance = 0.5"},
  };
  for (const auto& c : cases) {
    for (const fs::path& out : {existing, fresh}) {
      const CliRun r = run(std::string(c.args) + " --csv '" + out.string() + "'");
      EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
      EXPECT_NE(r.err.find(c.field), std::string::npos) << c.args << "\n" << r.err;
    }
  }
  EXPECT_EQ(slurp(existing), "precious\n");
  EXPECT_FALSE(fs::exists(fresh));
}

TEST_F(Cli, SimulateReportsTheGuardAndTheInjectedFault) {
  const CliRun r = run("simulate configs/guarded-nominal.yaml --controller pb --set fault.kind=nan_force "
                       "--set fault.time=1 --set simulation.duration=1.5 --csv '" + (dir_ / "run.csv").string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("guard on, injected fault: nan_force at 1 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("fault non_finite_force at 1.000 s"), std::string::npos) << r.out;
  // the CSV: the measured force is NaN in that one sample, the hold starts there and stays
  std::ifstream in(dir_ / "run.csv");
  std::string line;
  std::getline(in, line);
  int holding = 0, nan_rows = 0;
  while (std::getline(in, line)) {
    if (line.find(",nan,nan,1,non_finite_force") != std::string::npos) ++nan_rows;
    if (line.ends_with(",1,non_finite_force")) ++holding;
  }
  EXPECT_EQ(nan_rows, 1);
  EXPECT_EQ(holding, 501);  // t = 1.000 ... 1.500
  // a discrete-time warning goes to stderr and the run goes on
  const CliRun w = run("simulate configs/paper-2d-nominal.yaml --controller db --set simulation.control_period=0.02 "
                       "--set simulation.duration=0.1");
  EXPECT_EQ(w.status, 0);
  EXPECT_NE(w.err.find("impctl: warning: wall.stiffness = 1e+05: likely unstable in discrete time"), std::string::npos) << w.err;
}

}  // namespace

namespace {

// The JSON the command prints, against the golden metrics (tests/golden/scenario-metrics.json):
// every metric of every method of every shipped scenario, key by key, so that the JSON adapter
// (adapters/json) is held to the numbers too, not only the in-process RunMetrics. The golden
// file holds the pre-guard metric keys; the keys added since (guard, jacobian) are checked
// in the tests of their own.
TEST_F(Cli, SimulateJsonEqualsTheGoldenMetrics) {
  std::ifstream in(IMPCTL_SOURCE_DIR "/tests/golden/scenario-metrics.json");
  ASSERT_TRUE(in);
  const nlohmann::json golden = nlohmann::json::parse(in);
  int compared = 0;
  for (const auto& [file, runs] : golden.items()) {
    const CliRun r = run("simulate configs/" + file + " --json");
    ASSERT_EQ(r.status, 0) << file << ": " << r.err;
    const auto printed = nlohmann::json::parse(r.out)["runs"];
    ASSERT_EQ(printed.size(), runs.size()) << file;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      ASSERT_EQ(printed[i]["key"], runs[i]["key"]) << file;
      for (const auto& [key, want] : runs[i]["metrics"].items()) {
        const auto& got = printed[i]["metrics"][key];
        const std::string what = file + " " + runs[i]["key"].get<std::string>() + " " + key;
        if (want.is_number_float()) {
          ASSERT_TRUE(got.is_number()) << what;
          EXPECT_NEAR(got.get<double>(), want.get<double>(), test::kGoldenRelTol * std::abs(want.get<double>()) + test::kNumericAbsTol) << what;
        } else {
          EXPECT_EQ(got, want) << what;
        }
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 15 * 12);
}

}  // namespace

namespace {

double largest(const nlohmann::json& a) {
  if (a.is_number()) return std::abs(a.get<double>());
  double m = 0.0;
  for (const auto& x : a) m = std::max(m, largest(x));
  return m;
}

double max_difference(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number()) return std::abs(a.get<double>() - b.get<double>());
  double m = 0.0;
  EXPECT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) m = std::max(m, max_difference(a[i], b[i]));
  return m;
}

}  // namespace

TEST_F(Cli, RobotJsonOfTheUrdfAndTheMjcfAgree) {
  const CliRun kdl = run("robot models/panda.urdf --tip panda_link8 --json");
  const CliRun mj = run("robot models/panda.xml --site panda_link8 --json");
  ASSERT_EQ(kdl.status, 0) << kdl.err;
  ASSERT_EQ(mj.status, 0) << mj.err;
  const auto a = nlohmann::json::parse(kdl.out), b = nlohmann::json::parse(mj.out);
  EXPECT_EQ(a["schema"], "impctl.robot/1");
  EXPECT_EQ(a["model"]["backend"], "kdl");
  EXPECT_EQ(b["model"]["backend"], "mujoco");
  ASSERT_EQ(a["joints"].size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(a["joints"][i]["name"], b["joints"][i]["name"]);
    EXPECT_EQ(a["joints"][i]["position_min"], b["joints"][i]["position_min"]);
    EXPECT_EQ(a["joints"][i]["effort_max"], b["joints"][i]["effort_max"]);
  }
  EXPECT_EQ(a["joints"][3]["position_max"], -0.0698);
  EXPECT_TRUE(b["joints"][0]["velocity_max"].is_null());  // an MJCF has no velocity limits
  EXPECT_DOUBLE_EQ(a["total_mass"].get<double>(), b["total_mass"].get<double>());
  // the default configuration is mid-range, the same for both
  EXPECT_EQ(a["q"], b["q"]);
  EXPECT_LE(max_difference(a["p_WE"], b["p_WE"]), test::kModelAgreementTol);
  EXPECT_LE(max_difference(a["J_WE"], b["J_WE"]), test::kModelAgreementTol);
  // H and Lambda: MuJoCo's rebuilt inertias (tests/tolerances.hpp)
  EXPECT_LE(max_difference(a["H"], b["H"]), test::kMujocoInertiaRelTol * largest(a["H"]));
  EXPECT_EQ(a["task"]["axes"], "x,y,z");
  ASSERT_FALSE(a["task"]["singular"].get<bool>());
  EXPECT_LE(max_difference(a["task"]["lambda"], b["task"]["lambda"]),
            test::kMujocoInertiaRelTol * largest(a["task"]["lambda"]));
}

TEST_F(Cli, RobotTwoLinkThreeWaysAgreeAndTheTextNamesTheTerms) {
  const CliRun analytic = run("robot paper-two-link --at 0.3,1.2 --json");
  const CliRun urdf = run("robot models/two_link.urdf --tip tip --at 0.3,1.2 --json");
  ASSERT_EQ(analytic.status, 0) << analytic.err;
  ASSERT_EQ(urdf.status, 0) << urdf.err;
  const auto a = nlohmann::json::parse(analytic.out), b = nlohmann::json::parse(urdf.out);
  EXPECT_EQ(a["task"]["axes"], "x,y");  // two joints: the planar task by default
  EXPECT_LE(max_difference(a["task"]["lambda"], b["task"]["lambda"]),
            test::kModelAgreementTol * largest(a["task"]["lambda"]));
  const CliRun text = run("robot models/two_link.xml --site tip --at 0,0");
  ASSERT_EQ(text.status, 0) << text.err;
  for (const char* s : {"joint1", "joint2", "p_WE [m] = (0.7000, 0.0000, 0.0000)", "J_WE", "H [kg m^2]",
                        "singular here"}) {
    EXPECT_NE(text.out.find(s), std::string::npos) << s << "\n" << text.out;
  }
}

TEST_F(Cli, RobotBadInputExitsTwoAndNamesTheField) {
  const BadCase cases[] = {
      {"robot models/panda.urdf", "--tip = (missing)"},
      {"robot models/panda.urdf --tip nope", "--tip = nope: must name a link"},
      {"robot models/panda.xml --site nope", "--site = nope: must name a site of models/panda.xml (its sites: panda_link8)"},
      {"robot models/panda.xml --tip panda_link8", "--tip = panda_link8: is for a URDF"},
      {"robot models/panda.urdf --tip panda_link8 --at 1,2", "--at = 1,2: must give 7 joint values"},
      {"robot models/panda.urdf --tip panda_link8 --at 0,0,0,0.5,0,1,0", "--at[4] = 0.5: must lie within panda_joint4's"},
      {"robot models/panda.urdf --tip panda_link8 --at 0,0,0,x,0,1,0", "--at[4] = x: must be a finite number"},
      {"robot models/panda.urdf --tip panda_link8 --task x,q", "--task = x,q"},
      {"robot models/panda.urdf --tip panda_link8 --gravity 1,2", "--gravity = 1,2"},
      {"robot models/arm.stl", "model = models/arm.stl: must be a URDF (.urdf), an MJCF (.xml) or paper-two-link"},
      {"robot /nonexistent/arm.urdf --tip t", "model = /nonexistent/arm.urdf: must be a readable file"},
      {"robot /nonexistent/arm.xml --site s", "model = /nonexistent/arm.xml"},
      {"robot models/panda.urdf --tip panda_link8 --armature 0.1,0.1", "--armature = 2 values: must give one value per moving joint (7)"},
      {"robot models/panda.urdf --tip panda_link8 --armature 0.1,0.1,0.1,-1,0.1,0.1,0.1", "--armature[4] = -1"},
      {"robot models/panda.xml --site panda_link8 --armature 0.1", "--armature = 1 values: is for a URDF"},
  };
  expect_refused(cases);
}

TEST_F(Cli, InitWritesAScenarioThatSimulatesAndRefusesBadInput) {
  const std::string out = (dir_ / "ur5e-wall.yaml").string();
  const CliRun made = run("init models/ur5e.urdf --tip tool0 -o '" + out + "'");
  ASSERT_EQ(made.status, 0) << made.err;
  EXPECT_NE(made.out.find("impctl simulate " + out), std::string::npos) << made.out;
  EXPECT_NE(made.out.find("--plant mujoco"), std::string::npos) << made.out;
  const CliRun sim = run("simulate '" + out + "' --controller im --set simulation.duration=0.6");
  EXPECT_EQ(sim.status, 0) << sim.err;
  EXPECT_NE(sim.out.find(" ok"), std::string::npos) << sim.out;
  // an existing file is kept unless --force
  const std::string before = slurp(out);
  const CliRun again = run("init models/ur5e.urdf --tip tool0 --frequency 10 -o '" + out + "'");
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("--output"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(out), before);
  EXPECT_EQ(run("init models/ur5e.urdf --tip tool0 --frequency 10 --force -o '" + out + "'").status, 0);
  EXPECT_NE(slurp(out), before);
  // the shipped configs of the UR5e and the iiwa are what init writes for them (rewrite them with
  // the same command, run from the repository: `impctl init models/ur5e.urdf --tip tool0 -o configs/ur5e-wall.yaml --force`)
  for (const auto& [model, tip, config] : {std::tuple<std::string, std::string, std::string>{"ur5e", "tool0", "ur5e-wall"},
                                           {"iiwa14", "iiwa_flange", "iiwa14-wall"}}) {
    const CliRun shipped = run("init models/" + model + ".urdf --tip " + tip + " -o -");
    ASSERT_EQ(shipped.status, 0) << shipped.err;
    EXPECT_EQ(shipped.out, slurp(fs::path(IMPCTL_SOURCE_DIR) / "configs" / (config + ".yaml"))) << config;
  }
  const BadCase cases[] = {
      {"init models/ur5e.urdf", "--tip = (missing): must name the end-effector link of models/ur5e.urdf (its leaf links: tool0)"},
      {"init models/ur5e.urdf --tip tool0 --wall-distance -1 -o -", "--wall-distance = -1"},
      {"init models/ur5e.urdf --tip tool0 --task x,y -o -", "--task = x,y: must be x,y,z or x,y,z,rx,ry,rz"},
      {"init models/ur5e.urdf --tip tool0 --wall-axis w -o -", "--wall-axis = w"},
      {"init models/ur5e.urdf --tip tool0 --wall-distance 3 -o -", "carries the task"},
      {"init models/ur5e.urdf --tip tool0 --mjcf models/panda.xml -o -", "--mjcf = models/panda.xml"},
  };
  expect_refused(cases);
}

TEST_F(Cli, RobotListsTheFilesNamedPoses) {
  const std::string file = "tests/models/menagerie_layout/iiwa14.xml --site attachment_site";
  const CliRun text = run("robot " + file);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("named pose home: q = (0.0000, 0.7854, 0.0000, -1.5708, 0.0000, 0.7854, 0.0000)"),
            std::string::npos) << text.out;
  EXPECT_NE(text.err.find("impctl: note:"), std::string::npos) << "what was left out of the file is said";
  const CliRun json = run("robot " + file + " --json");
  ASSERT_EQ(json.status, 0) << json.err;
  const auto poses = nlohmann::json::parse(json.out)["poses"];
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0]["name"], "home");
  EXPECT_DOUBLE_EQ(poses[0]["q"][3].get<double>(), -1.5708);
  // a file without keyframes has none
  EXPECT_FALSE(nlohmann::json::parse(run("robot models/panda.xml --site panda_link8 --json").out).contains("poses"));
}

TEST_F(Cli, SimulateJsonCarriesTheScene) {
  const CliRun r = run("simulate configs/paper-2d-double-stiffness.yaml --controller im --set simulation.duration=0.2 "
                       "--set wall.point=[0.55,0.1] --set robot.model=models/two_link.xml --set robot.site=tip --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto scene = nlohmann::json::parse(r.out)["scene"];
  EXPECT_EQ(scene["wall"]["point"], nlohmann::json({0.55, 0.1, 0.0}));  // in W
  EXPECT_EQ(scene["wall"]["normal"], nlohmann::json({1.0, 0.0, 0.0}));
  EXPECT_EQ(scene["wall"]["stiffness"], 2e5);  // the double-stiffness scenario's wall
  EXPECT_EQ(scene["robot"]["model"], "models/two_link.xml");
  EXPECT_EQ(scene["robot"]["site"], "tip");
  EXPECT_EQ(scene["controller_model"]["model"], "models/two_link.xml");
  EXPECT_EQ(scene["task_axes"], nlohmann::json({"x", "y"}));
}

TEST_F(Cli, SimulateCsvNamesTheArmsJoints) {
  // the two-link MJCF with its joints renamed: the CSV's joint columns follow the file
  std::string xml = slurp(fs::path(IMPCTL_SOURCE_DIR) / "models" / "two_link.xml");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"name=\"joint1\"", "name=\"shoulder\""},
                                 {"name=\"joint2\"", "name=\"elbow\""}}) {
    const auto at = xml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    xml.replace(at, from.size(), to);
  }
  const fs::path model = dir_ / "renamed.xml", csv = dir_ / "run.csv";
  std::ofstream(model) << xml;
  const CliRun r = run("simulate configs/paper-2d-double-stiffness.yaml --controller db --set simulation.duration=0.05 "
                       "--set robot.model=" + model.string() + " --set robot.site=tip --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "method,t,q_shoulder,q_elbow,qdot_shoulder,qdot_elbow,x,y,xdot,ydot,x_model,y_model,x0,y0,Fx,Fy,"
                    "tau_shoulder,tau_elbow,ref_x,ref_y,in_contact,Fx_measured,Fy_measured,holding,fault");
}

namespace {
// a sweep's CSV, written and read back
std::string sweep_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

// impctl sweep: the same rows byte for byte on 1 and 2 threads; a file cut mid-row (a kill) is
// resumed to the same bytes; another sweep's file is refused, naming --csv; a bad axis is named.
TEST_F(Cli, SweepIsTheSameOnAnyThreadsAndResumes) {
  const std::string base = "sweep configs/paper-2d-nominal.yaml --grid controller_model.end_mass=2:6:3 "
                           "--grid wall.stiffness=5e4:2e5:2 --set simulation.duration=1 --csv ";
  const std::string one = (dir_ / "one.csv").string(), two = (dir_ / "two.csv").string();
  const CliRun a = run(base + "'" + one + "' --jobs 1");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.out.find("6 points x 3 methods = 18 runs"), std::string::npos) << a.out;
  const CliRun b = run(base + "'" + two + "' --jobs 2");
  ASSERT_EQ(b.status, 0) << b.err;
  const std::string full = sweep_file(one);
  EXPECT_EQ(full, sweep_file(two));
  EXPECT_EQ(std::count(full.begin(), full.end(), '\n'), 2 + 18);
  // cut after 2 whole points, one row of the third and half its next (a kill), then resumed: the
  // third point's row is dropped with it, and the point computed again
  std::size_t cut = 0;
  for (int lines = 0; lines < 2 + 6 + 1; ++lines) cut = full.find('\n', cut) + 1;
  {
    std::ofstream out(two, std::ios::binary | std::ios::trunc);
    out << full.substr(0, cut + 20);
  }
  const CliRun c = run(base + "'" + two + "' --jobs 2");
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.out.find("(2 points resumed from the file)"), std::string::npos) << c.out;
  EXPECT_EQ(full, sweep_file(two));
  // another sweep into the same file is refused
  const CliRun d = run("sweep configs/paper-2d-nominal.yaml --grid wall.stiffness=5e4:2e5:2 --csv '" + two + "'");
  EXPECT_EQ(d.status, 2);
  EXPECT_NE(d.err.find("--csv = '" + two + "': holds another sweep"), std::string::npos) << d.err;
  EXPECT_EQ(full, sweep_file(two));
  const CliRun e = run("sweep configs/paper-2d-nominal.yaml --grid wall.stiffnes=5e4:2e5:2 --csv '" + one + "x'");
  EXPECT_EQ(e.status, 2);
  EXPECT_NE(e.err.find("wall.stiffnes"), std::string::npos) << e.err;
}

// impctl sweep --points: each point is the scenario with its keys set, as --set would (its rows'
// metrics equal a sweep with those --set); the columns are the label and every key of the file,
// empty where a point keeps the scenario's value; a resume needs the same file (its digest is in
// the signature); a bad point is named by its number, label and key.
TEST_F(Cli, SweepOverAPointsFileIsEachPointSetAsBySetAndResumes) {
  const std::string points = (dir_ / "points.yaml").string(), csv = (dir_ / "points.csv").string();
  const auto write = [](const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
  };
  write(points,
        "- label: as shipped\n"
        "- label: elbow down, heavier belief\n  start.elbow: down\n  controller_model.end_mass: 6\n"
        "- robot.gravity: [0, -9.81]\n  controller_model.gravity: [0, -9.81]\n");
  const std::string base = "sweep configs/paper-2d-double-load.yaml --set simulation.duration=0.3 --jobs 2 ";
  const CliRun a = run(base + "--points '" + points + "' --csv '" + csv + "'");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.out.find("3 points x 3 methods = 9 runs"), std::string::npos) << a.out;
  const std::string full = sweep_file(csv);
  std::istringstream lines(full);
  std::string signature, header;
  std::getline(lines, signature);
  std::getline(lines, header);
  EXPECT_NE(signature.find("--points " + points + " (3 points, FNV-1a "), std::string::npos) << signature;
  EXPECT_EQ(header.rfind("point,method,label,start.elbow,controller_model.end_mass,robot.gravity,"
                         "controller_model.gravity,status,", 0), 0u) << header;
  std::vector<std::string> rows;
  for (std::string row; std::getline(lines, row);) rows.push_back(row);
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_EQ(rows[0].rfind("0,db,as shipped,,,,,ok,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[4].rfind("1,pb,\"elbow down, heavier belief\",down,6,,,ok,", 0), 0u) << rows[4];
  EXPECT_EQ(rows[8].rfind("2,im,,,,\"[0, -9.81]\",\"[0, -9.81]\",ok,", 0), 0u) << rows[8];
  // the metrics (from the status on) of each point against a one-point sweep with --set
  const auto metrics_of = [](const std::string& row) { return row.substr(row.find(",ok,")); };
  const std::vector<std::string> sets = {"", "--set start.elbow=down --set controller_model.end_mass=6 ",
                                         "--set 'robot.gravity=[0,-9.81]' --set 'controller_model.gravity=[0,-9.81]' "};
  for (std::size_t p = 0; p < sets.size(); ++p) {
    const std::string one = (dir_ / ("one" + std::to_string(p) + ".csv")).string();
    ASSERT_EQ(run(base + sets[p] + "--grid simulation.duration=0.3:0.3:1 --csv '" + one + "'").status, 0);
    std::istringstream in(sweep_file(one));
    std::string line;
    std::getline(in, line);
    std::getline(in, line);
    for (std::size_t m = 0; m < 3; ++m) {
      ASSERT_TRUE(std::getline(in, line));
      EXPECT_EQ(metrics_of(line), metrics_of(rows[3 * p + m])) << "point " << p << " method " << m;
    }
  }
  // the three points differ (the elbow and the gravity change the runs)
  EXPECT_NE(metrics_of(rows[0]), metrics_of(rows[3]));
  EXPECT_NE(metrics_of(rows[0]), metrics_of(rows[6]));
  // resumed after a kill mid-row: the same bytes; the points file changed: refused
  std::size_t cut = 0;
  for (int n = 0; n < 2 + 4; ++n) cut = full.find('\n', cut) + 1;
  write(csv, full.substr(0, cut + 10));
  const CliRun b = run(base + "--points '" + points + "' --csv '" + csv + "'");
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(b.out.find("(1 points resumed from the file)"), std::string::npos) << b.out;
  EXPECT_EQ(sweep_file(csv), full);
  // one value changed: the same points, keys and header, another file
  write(points,
        "- label: as shipped\n"
        "- label: elbow down, heavier belief\n  start.elbow: down\n  controller_model.end_mass: 7\n"
        "- robot.gravity: [0, -9.81]\n  controller_model.gravity: [0, -9.81]\n");
  const CliRun c = run(base + "--points '" + points + "' --csv '" + csv + "'");
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("holds another sweep"), std::string::npos) << c.err;
  EXPECT_EQ(sweep_file(csv), full);
  // bad points, each named
  const auto refused = [&](const std::string& text, const std::string& args, const std::string& expected) {
    write(points, text);
    const CliRun r = run(base + args + "--points '" + points + "' --csv '" + (dir_ / "bad.csv").string() + "'");
    EXPECT_EQ(r.status, 2) << text;
    EXPECT_NE(r.err.find(expected), std::string::npos) << text << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad.csv")) << text;
  };
  refused("- label: fine\n- label: typo\n  start.elbw: down\n", "",
          "--points = '" + points + "' point 2 (typo): ");
  refused("- label: fine\n- label: typo\n  start.elbw: down\n", "", "start.elbw");
  refused("- start.elbow: sideways\n", "", "point 1: ");
  refused("start.elbow: down\n", "", "must be a non-empty YAML sequence of points");
  refused("[]\n", "", "must be a non-empty YAML sequence of points");
  refused("- start.elbow: down\n  start.elbow: up\n", "", "point 1 key start.elbow: is given twice");
  refused("- task.x_outside:\n", "", "point 1 key task.x_outside: has no value");
  refused("- label: fine\n", "--grid wall.stiffness=1e5:2e5:2 ", "cannot be given with --grid");
  const CliRun missing = run(base + "--points '" + (dir_ / "none.yaml").string() + "' --csv '" +
                             (dir_ / "bad.csv").string() + "'");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("--points = '" + (dir_ / "none.yaml").string() + "': must be a readable YAML file"),
            std::string::npos) << missing.err;
}

// Ctrl-C: a sweep stops keeping its whole points (exit 130, the message says where it resumes)
// and the same command completes it to the bytes of an uninterrupted sweep; a simulate stopped
// midway writes nothing and leaves no temporary file.
TEST_F(Cli, CtrlCStopsCleanly) {
  // 12 points of 1 s runs: long enough to be stopped after its first point (polled every 50 ms),
  // short under the sanitizers (whose build runs this too)
  const std::string args = "sweep configs/paper-2d-nominal.yaml --grid controller_model.end_mass=2:8:12 "
                           "--set simulation.duration=1 --jobs 1 --csv ";
  const std::string whole = (dir_ / "whole.csv").string(), cut = (dir_ / "cut.csv").string();
  ASSERT_EQ(run(args + "'" + whole + "'").status, 0);
  // `until`: a shell condition to wait for before the signal (a first whole point written)
  const auto interrupted = [&](const std::string& command, const std::string& until, const std::string& signal = "INT") {
    const fs::path status = dir_ / "status", err = dir_ / "err", script = dir_ / "stop.sh";
    {
      std::ofstream sh(script);
      sh << "cd '" IMPCTL_SOURCE_DIR "'\n'" << cli_under_test() << "' " << command << " >/dev/null 2>'" << err.string()
         << "' &\npid=$!\nfor i in $(seq 600); do " << until << " && break; sleep 0.05; done\nkill -" << signal << " $pid\nwait $pid\necho $? >'" << status.string() << "'\n";
    }
    EXPECT_EQ(std::system(("bash '" + script.string() + "'").c_str()), 0);
    return std::make_pair(std::stoi(slurp(status)), slurp(err));
  };
  const auto [code, message] = interrupted(args + "'" + cut + "'", "[ $(cat '" + cut + "' 2>/dev/null | wc -l) -ge 5 ]");
  EXPECT_EQ(code, 130) << message;
  EXPECT_NE(message.find("impctl: interrupted: "), std::string::npos) << message;
  EXPECT_NE(message.find("the same command resumes from point"), std::string::npos) << message;
  const std::string kept = slurp(cut);
  const long lines = std::count(kept.begin(), kept.end(), '\n');
  EXPECT_EQ((lines - 2) % 3, 0) << kept;  // whole points only
  EXPECT_GT(lines, 2);
  EXPECT_LT(lines, 2 + 36);
  EXPECT_EQ(slurp(whole).compare(0, kept.size(), kept), 0);
  ASSERT_EQ(run(args + "'" + cut + "'").status, 0);
  EXPECT_EQ(slurp(cut), slurp(whole));
  // simulate, stopped by SIGTERM (as a service manager stops it): nothing under the name, no
  // .part file, exit 128 + 15
  const std::string series = (dir_ / "series.csv").string();
  // the signal once the run is under way: its temporary file exists (made just before the runs
  // install the handler; a fixed sleep raced a slow start under ThreadSanitizer on a loaded machine)
  const auto [sim_code, sim_message] =
      interrupted("simulate configs/panda-wall.yaml --csv '" + series + "'",
                  "ls '" + series + ".part-'* >/dev/null 2>&1 && sleep 0.3", "TERM");
  EXPECT_EQ(sim_code, 143) << sim_message;
  EXPECT_NE(sim_message.find("nothing was written"), std::string::npos) << sim_message;
  for (const auto& f : fs::directory_iterator(dir_)) {
    EXPECT_EQ(f.path().filename().string().find("series.csv"), std::string::npos) << f.path();  // nor .part
  }
}

// --- hostile input and failing outputs (issue 13): every write checked, every config bounded

namespace {

// a shell command line with IMPCTL for the CLI, run from the source tree; its exit status
// (128 + N for a child killed by signal N, as the shell reports it) and stderr
struct ShellRun {
  int status = -1;
  std::string err;
};
ShellRun shell(const fs::path& dir, const std::string& script_text) {
  const fs::path script = dir / "run.sh", err = dir / "shell.err", status = dir / "shell.status";
  {
    std::ofstream sh(script);
    sh << "cd '" IMPCTL_SOURCE_DIR "'\nIMPCTL='" << cli_under_test() << "'\n" << script_text << " 2>'" << err.string()
       << "'\necho $? >'" << status.string() << "'\n";
  }
  EXPECT_EQ(std::system(("bash '" + script.string() + "'").c_str()), 0);
  ShellRun r;
  r.status = std::stoi(slurp(status));
  r.err = slurp(err);
  fs::remove(script);
  fs::remove(err);
  fs::remove(status);
  return r;
}

// the files of `dir` (the tests' scratch files aside)
std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& f : fs::directory_iterator(dir)) {
    const std::string n = f.path().filename().string();
    if (n != "stdout" && n != "stderr") names.push_back(n);
  }
  return names;
}

}  // namespace

TEST_F(Cli, AFailedWriteIsAnErrorAndLeavesNoPartialFile) {
  // a full device: the CSV streamed into it, the failure named with its reason, exit 3, and
  // /dev/full still the device (never renamed over)
  const CliRun full = run("simulate configs/paper-2d-nominal.yaml --controller db --csv /dev/full");
  EXPECT_EQ(full.status, 3) << full.err;
  EXPECT_NE(full.err.find("--csv = '/dev/full': could not be written: No space left on device"), std::string::npos)
      << full.err;
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  // stdout on a full device
  const ShellRun json = shell(dir_, "\"$IMPCTL\" analyze --json >/dev/full");
  EXPECT_EQ(json.status, 3) << json.err;
  EXPECT_NE(json.err.find("impctl: error: stdout could not be written: No space left on device"), std::string::npos)
      << json.err;
  // a regular file on a "disk" that fills up (a file-size limit of 64 KiB; SIGXFSZ ignored, so
  // the write fails with EFBIG as on a full disk): an error, and nothing under the name, no
  // temporary file beside it
  const fs::path series = dir_ / "series.csv";
  const ShellRun big = shell(dir_, "(trap '' XFSZ; ulimit -f 64; \"$IMPCTL\" simulate configs/paper-2d-nominal.yaml "
                                   "--controller db --csv '" + series.string() + "' >/dev/null)");
  EXPECT_EQ(big.status, 3) << big.err;
  EXPECT_NE(big.err.find("could not be written: File too large"), std::string::npos) << big.err;
  EXPECT_TRUE(files_in(dir_).empty()) << files_in(dir_).front();
  // the same limit on the 1-D sweep's CSV (written whole at the end)
  const fs::path sweep = dir_ / "sweep.csv";
  const ShellRun sweep_run = shell(dir_, "(trap '' XFSZ; ulimit -f 16; \"$IMPCTL\" analyze --sweep eps_B=-0.8:0.8:2001 "
                                         "--csv '" + sweep.string() + "')");
  EXPECT_EQ(sweep_run.status, 3) << sweep_run.err;
  EXPECT_TRUE(files_in(dir_).empty()) << files_in(dir_).front();
  // a folder that does not exist: named, exit 3, before any run
  const CliRun missing = run("simulate configs/paper-2d-nominal.yaml --csv /nonexistent-folder/x.csv");
  EXPECT_EQ(missing.status, 3) << missing.err;
  EXPECT_NE(missing.err.find("--csv = '/nonexistent-folder/x.csv': cannot be created"), std::string::npos) << missing.err;
  // a sweep resumes from its file: a device is refused (bad input), and /dev/full is untouched
  const CliRun device = run("sweep configs/paper-2d-nominal.yaml --grid wall.stiffness=1e5:2e5:2 --csv /dev/full");
  EXPECT_EQ(device.status, 2) << device.err;
  EXPECT_NE(device.err.find("--csv = '/dev/full': must be a regular file"), std::string::npos) << device.err;
}

TEST_F(Cli, ACommittedOutputIsOnDiskBeforeItReplacesTheOldOne) {
  // Debian's strace watches the system calls from outside: the temporary file's data is synced
  // (an fsync of its descriptor) before it is renamed over the output's name. And a sync that
  // fails (strace injects EIO into every fsync) is an error, exit 3: the old file kept as it
  // was, no temporary file left beside it
  ASSERT_EQ(std::system("command -v strace >/dev/null"), 0) << "no strace (tools/ensure-deps.sh installs it)";
  const fs::path csv = dir_ / "run.csv", log = dir_ / "calls.log";
  const std::string simulate = "\"$IMPCTL\" simulate configs/paper-2d-nominal.yaml --controller db "
                               "--set simulation.duration=0.3 --csv '" + csv.string() + "' >/dev/null";
  // LeakSanitizer refuses to run under ptrace (strace): off for the traced runs alone, the last
  // detect_leaks of ASAN_OPTIONS being the one that counts (the other CLI tests keep it)
  const std::string strace = "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" strace -f -qq ";
  const ShellRun ok = shell(dir_, strace + "-s 4096 -e trace=openat,fsync,fdatasync,rename,renameat,renameat2 -o '" +
                                      log.string() + "' " + simulate);
  ASSERT_EQ(ok.status, 0) << ok.err;
  std::vector<std::string> calls;
  {
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) calls.push_back(line);
  }
  fs::remove(log);
  const auto quoted = [](const std::string& line) {  // the call's string arguments, in order
    std::vector<std::string> out;
    for (std::size_t a = line.find('"'); a != std::string::npos; a = line.find('"', a + 1)) {
      const std::size_t b = line.find('"', a + 1);
      if (b == std::string::npos) break;
      out.push_back(line.substr(a + 1, b - a - 1));
      a = b;
    }
    return out;
  };
  std::size_t renamed = calls.size();
  std::string temp;
  for (std::size_t i = 0; i < calls.size(); ++i) {
    const auto args = quoted(calls[i]);
    if (calls[i].find("rename") != std::string::npos && args.size() == 2 && args[1] == csv.string() &&
        calls[i].find("= 0") != std::string::npos) {
      renamed = i;
      temp = args[0];
    }
  }
  ASSERT_LT(renamed, calls.size()) << "no rename onto " << csv;
  EXPECT_EQ(temp.rfind(csv.string() + ".part-", 0), 0u) << temp;
  std::size_t opened = calls.size();
  std::string fd;
  for (std::size_t i = 0; i < renamed; ++i) {
    const auto args = quoted(calls[i]);
    const std::size_t eq = calls[i].rfind("= ");
    if (calls[i].find("openat(") != std::string::npos && !args.empty() && args[0] == temp && eq != std::string::npos) {
      opened = i;
      fd = calls[i].substr(eq + 2);
    }
  }
  ASSERT_LT(opened, renamed) << "the temporary file " << temp << " was not opened before its rename";
  bool synced = false;
  for (std::size_t i = opened + 1; i < renamed; ++i) {
    if (calls[i].find("fsync(" + fd + ")") != std::string::npos && calls[i].find("= 0") != std::string::npos) synced = true;
  }
  EXPECT_TRUE(synced) << "no fsync(" << fd << ") of " << temp << " before it replaced " << csv;

  // a failing sync: the old file stays whole, nothing beside it
  { std::ofstream(csv) << "the old file\n"; }
  const ShellRun failed = shell(dir_, strace + "-o /dev/null -e trace=fsync -e inject=fsync:error=EIO " + simulate);
  EXPECT_EQ(failed.status, 3) << failed.err;
  EXPECT_NE(failed.err.find("--csv = '" + csv.string() + "': could not be written (sync): Input/output error"),
            std::string::npos)
      << failed.err;
  const std::string kept = slurp(csv);
  EXPECT_TRUE(kept == "the old file\n") << "the old file was replaced: " << kept.size() << " bytes now, starting "
                                          << kept.substr(0, 40);
  EXPECT_EQ(files_in(dir_), std::vector<std::string>{"run.csv"});
}

TEST_F(Cli, AClosedPipeEndsQuietly) {
  // a 1-D sweep's CSV of about 0.5 MB to stdout, its reader gone after 100 bytes: the writer ends
  // by SIGPIPE (exit 141 as the shell reports it), with nothing on stderr; and the same when
  // SIGPIPE is ignored (a parent that ignores it passes that on): EPIPE, then a quiet 141
  const std::string command = "\"$IMPCTL\" analyze --sweep eps_B=-0.8:0.8:4001 | head -c 100 >/dev/null; "
                              "exit ${PIPESTATUS[0]}";
  const ShellRun killed = shell(dir_, "(" + command + ")");
  EXPECT_EQ(killed.status, 141) << killed.err;
  EXPECT_EQ(killed.err, "");
  const ShellRun ignored = shell(dir_, "(trap '' PIPE; " + command + ")");
  EXPECT_EQ(ignored.status, 141) << ignored.err;
  EXPECT_EQ(ignored.err, "");
}

TEST_F(Cli, AHostileConfigIsRefusedAtOnce) {
  // the "billion laughs": nine aliases of nine, eight deep (9^9 numbers once expanded) in 400 bytes
  std::string bomb = "a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  std::string previous = "a";
  for (int level = 1; level <= 8; ++level) {
    const std::string name = "b" + std::to_string(level);
    bomb += name + ": &" + name + " [";
    for (int i = 0; i < 9; ++i) bomb += (i ? ", *" : "*") + previous;
    bomb += "]\n";
    previous = name;
  }
  bomb += "plant: {mass: *b8}\n";
  const fs::path bomb_file = dir_ / "bomb.yaml";
  std::ofstream(bomb_file) << bomb;
  const fs::path deep_file = dir_ / "deep.yaml";
  std::ofstream(deep_file) << "plant: {mass: " << std::string(40, '[') << "1" << std::string(40, ']') << "}\n";
  const fs::path big_file = dir_ / "big.yaml";
  std::ofstream(big_file) << std::string(2 << 20, '#') << "\n";
  const struct {
    std::string args, message;
  } cases[] = {
      {"analyze --config '" + bomb_file.string() + "'", "must have at most 100000 nodes once its aliases are expanded"},
      {"simulate '" + bomb_file.string() + "'", "must have at most 100000 nodes once its aliases are expanded"},
      {"analyze --config '" + deep_file.string() + "'", "must nest at most 32 levels"},
      {"analyze --config '" + big_file.string() + "'", "must be at most 1048576 bytes"},
      {"analyze --config /dev/zero", "--config = '/dev/zero': must be a YAML file; this is a character device"},
      {"analyze --set 'plant.mass=" + std::string(40, '[') + "1" + std::string(40, ']') + "'",
       "plant.mass = (--set value): must nest at most 32 levels"},
  };
  for (const auto& c : cases) {
    const auto start = std::chrono::steady_clock::now();
    const CliRun r = run(c.args);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    // a bound, not a benchmark: refused at once rather than expanded (the bomb ran until killed)
    EXPECT_LT(seconds, 5.0) << c.args;
  }
}

// No silent nonsense: what would otherwise run something other than what the user named, or
// replace one of their files, is an error naming the field and what was expected (exit 2), and
// nothing is written.
TEST_F(Cli, AScenarioThatIsNotAFileIsAnErrorInEveryCommand) {
  const fs::path empty = dir_ / "empty.yaml", comments = dir_ / "comments.yaml", out = dir_ / "out.csv";
  std::ofstream(empty) << "";
  std::ofstream(comments) << "# a scenario to come\n\n   # nothing yet\n";
  const struct {
    std::string path, message;
  } inputs[] = {
      {dir_.string(), "must be a YAML file; this is a folder"},
      {"/dev/null", "must be a YAML file; this is a character device"},
      {empty.string(), "must hold a YAML document; the file is empty"},
      {comments.string(), "must hold a YAML document; the file is empty (or only comments)"},
  };
  for (const auto& in : inputs) {
    const std::string q = "'" + in.path + "'";
    for (const std::string& args :
         {"simulate " + q, "sweep " + q + " --grid wall.stiffness=1e5:2e5:2 --csv '" + out.string() + "'",
          "tune --scenario " + q + " --uncertainty eps_M=-0.2:0.2", "analyze --config " + q}) {
      const CliRun r = run(args);
      EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
      EXPECT_NE(r.err.find(in.message), std::string::npos) << args << "\n" << r.err;
      EXPECT_FALSE(fs::exists(out)) << args;
    }
  }
}

TEST_F(Cli, AnOutputThatIsOneOfTheInputsIsRefusedAndTheInputKept) {
  // every file that a broken check would overwrite is a copy in the test's folder, never the
  // repository's (a mutant of the check once wrote a CSV over models/panda.urdf)
  const fs::path mine = dir_ / "mine.yaml", alias = dir_ / "alias.yaml", config = dir_ / "config.yaml";
  const fs::path urdf = dir_ / "panda.urdf", mjcf = dir_ / "panda.xml";
  fs::copy_file(IMPCTL_SOURCE_DIR "/configs/paper-2d-nominal.yaml", mine);
  fs::copy_file(IMPCTL_SOURCE_DIR "/models/panda.urdf", urdf);
  fs::copy_file(IMPCTL_SOURCE_DIR "/models/panda.xml", mjcf);
  const std::string panda = "simulate configs/panda-wall.yaml --set robot.model='" + urdf.string() + "' --set robot.mjcf='" +
                            mjcf.string() + "' --csv ";
  fs::create_hard_link(mine, alias);  // a second name of the same file
  std::ofstream(config) << "plant:\n  mass: 1\n";
  // a variant whose base is `mine`: the base is an input too
  const fs::path variant = dir_ / "variant.yaml";
  std::ofstream(variant) << "base: mine.yaml\nwall:\n  stiffness: 2e5\n";
  const std::string scenario = slurp(mine), analysis = slurp(config);
  const auto q = [](const fs::path& p) { return "'" + p.string() + "'"; };
  const struct {
    std::string args, message;
  } cases[] = {
      {"simulate " + q(mine) + " --csv " + q(mine), "--csv = '" + mine.string() + "': must not be the run's input scenario"},
      {"simulate " + q(mine) + " --csv " + q(alias), "--csv = '" + alias.string() + "': must not be the run's input scenario"},
      {panda + q(mjcf), "must not be the run's input robot.mjcf"},
      {panda + q(urdf), "must not be the run's input robot.model"},
      {"analyze --config " + q(config) + " --sweep eps_M=0:1:3 --csv " + q(config), "must not be the run's input --config"},
      {"tune --config " + q(config) + " --csv " + q(config), "must not be the run's input --config"},
      {"tune --scenario " + q(mine) + " --validation-csv " + q(mine), "must not be the run's input --scenario"},
      {"sweep " + q(mine) + " --grid wall.stiffness=1e5:2e5:2 --csv " + q(alias), "must not be the run's input scenario"},
      {"simulate " + q(variant) + " --csv " + q(mine), "must not be the run's input base"},
      {"sweep " + q(variant) + " --grid wall.stiffness=1e5:2e5:2 --csv " + q(alias), "must not be the run's input base"},
      {"tune --scenario " + q(variant) + " --csv " + q(mine), "must not be the run's input base"},
  };
  const std::string urdf_text = slurp(urdf), mjcf_text = slurp(mjcf);
  for (const auto& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_EQ(slurp(mine), scenario);
  EXPECT_EQ(slurp(config), analysis);
  EXPECT_EQ(slurp(urdf), urdf_text);
  EXPECT_EQ(slurp(mjcf), mjcf_text);
}

TEST_F(Cli, AKeyGivenTwiceOrASecondDocumentIsAnError) {
  const auto file = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return "'" + (dir_ / name).string() + "'";
  };
  const std::string nominal = slurp(IMPCTL_SOURCE_DIR "/configs/paper-2d-nominal.yaml");
  const struct {
    std::string args, message;
  } cases[] = {
      // an edit appended at the end of a file: YAML keeps the first, so it would be ignored
      {"simulate " + file("section.yaml", nominal + "\nwall:\n  stiffness: 2e5\n"), "wall = '"},
      {"simulate " + file("section.yaml", nominal + "\nwall:\n  stiffness: 2e5\n"), "must be given once; YAML keeps the first"},
      {"simulate " + file("key.yaml", "wall:\n  stiffness: 1e5\n  damping: 0\n  stiffness: 2e5\n"),
       "wall.stiffness = '" + (dir_ / "key.yaml").string() + "' lines 2 and 4: must be given once"},
      {"analyze --config " + file("analysis.yaml", "plant:\n  mass: 1\n  mass: 2\n"), "plant.mass = '"},
      {"simulate " + file("two.yaml", nominal + "---\nwall:\n  stiffness: 2e5\n"),
       "must hold one YAML document; it holds more (a line '---' starts another, at line " +
           std::to_string(std::count(nominal.begin(), nominal.end(), '\n') + 1) + ")"},
      // in a file that names a base too: its own keys are checked before the merge
      {"simulate " + file("variant.yaml", "base: " IMPCTL_SOURCE_DIR "/configs/paper-2d-nominal.yaml\nwall:\n  stiffness: 1e5\n"
                                          "  stiffness: 2e5\n"),
       "lines 3 and 4: must be given once"},
      {"sweep configs/paper-2d-nominal.yaml --points " + file("points.yaml", "- {wall.stiffness: 1e5, wall.stiffness: 2e5}\n") +
           " --csv '" + (dir_ / "out.csv").string() + "'",
       "point 1 key wall.stiffness: is given twice in the point"},
  };
  for (const auto& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out.csv"));
}

TEST_F(Cli, ALookAlikeCharacterInAKeyIsNamed) {
  // a Cyrillic es (U+0441) for the Latin c, and a non-breaking space (U+00A0) after the key
  const CliRun cyrillic = run("simulate configs/paper-2d-nominal.yaml --set 'wall.stiffne\xd1\x81s=1'");
  EXPECT_EQ(cyrillic.status, 2) << cyrillic.err;
  EXPECT_NE(cyrillic.err.find("did you mean wall.stiffness?); it holds U+0441 at character 13"), std::string::npos) << cyrillic.err;
  const CliRun nbsp = run("simulate configs/paper-2d-nominal.yaml --set 'wall.stiffness\xc2\xa0=1'");
  EXPECT_EQ(nbsp.status, 2) << nbsp.err;
  EXPECT_NE(nbsp.err.find("it holds U+00A0 at character 15"), std::string::npos) << nbsp.err;
  // in a file too, and a plain typo names no character
  std::ofstream(dir_ / "s.yaml") << "wall:\n  stiff\xd0\xb5ss: 1e5\n";  // a Cyrillic ie for the e
  const CliRun in_file = run("simulate '" + (dir_ / "s.yaml").string() + "'");
  EXPECT_EQ(in_file.status, 2);
  EXPECT_NE(in_file.err.find("it holds U+0435 at character 11"), std::string::npos) << in_file.err;
  const CliRun typo = run("simulate configs/paper-2d-nominal.yaml --set wall.stifness=1");
  EXPECT_EQ(typo.err.find("it holds"), std::string::npos) << typo.err;
}

TEST_F(Cli, ASweepAxisGivenTwiceAndAnEditedResumeAreErrors) {
  const std::string csv = (dir_ / "s.csv").string();
  const std::string base = "sweep configs/paper-2d-nominal.yaml --controller db --set simulation.duration=0.3 --csv '" + csv + "' ";
  const CliRun twice = run(base + "--grid wall.stiffness=1e5:2e5:2 --grid wall.stiffness=3e5:4e5:2");
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.err.find("--grid = 'wall.stiffness': sets wall.stiffness, which axis 1 already sweeps"), std::string::npos)
      << twice.err;
  EXPECT_FALSE(fs::exists(csv));
  const CliRun done = run(base + "--grid wall.stiffness=1e5:2e5:2 --jobs 1000");
  ASSERT_EQ(done.status, 0) << done.err;
  EXPECT_NE(done.out.find(" on 2 threads "), std::string::npos) << done.out;  // one per point, not 1000
  const std::string full = slurp(csv);
  // a whole row whose swept value was edited by hand, or with a column added, is not this sweep's
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"\n1,db,2e+05,", "\n1,db,2.5e+05,"},
                                 {"\n1,db,2e+05,ok,", "\n1,db,2e+05,ok,0,"}}) {
    std::string edited = full;
    ASSERT_NE(edited.find(from), std::string::npos) << full;
    edited.replace(edited.find(from), from.size(), to);
    std::ofstream(csv, std::ios::binary | std::ios::trunc) << edited;
    const CliRun r = run(base + "--grid wall.stiffness=1e5:2e5:2");
    EXPECT_EQ(r.status, 2) << to;
    EXPECT_NE(r.err.find("line 4: must be row 2 of this sweep, starting '1,db,2e+05,'"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(csv), edited);  // refused, not cut
  }
}

TEST_F(Cli, TheMuJoCoPlantMustBeTheArmOfTheModel) {
  // the Panda's URDF with one joint renamed, as another 7-joint arm would be: robot.mjcf left at the Panda
  std::string urdf = slurp(IMPCTL_SOURCE_DIR "/models/panda.urdf");
  for (std::size_t at; (at = urdf.find("panda_joint3")) != std::string::npos;) urdf.replace(at, 12, "other_joint3");
  std::ofstream(dir_ / "other.urdf") << urdf;
  const std::string other = (dir_ / "other.urdf").string();
  const CliRun r = run("simulate configs/panda-wall.yaml --plant mujoco --controller db --set robot.model='" + other + "'");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.err.find("robot.mjcf = 'models/panda.xml': must be the MJCF of robot.model's arm, joint for joint"),
            std::string::npos) << r.err;
  EXPECT_NE(r.err.find("joint 3 is 'panda_joint3' (revolute) in robot.mjcf ('models/panda.xml') and 'other_joint3' "
                       "(revolute) in robot.model ('" + other + "')"),
            std::string::npos) << r.err;
  // the controllers' arm must be the true arm's too
  const CliRun belief = run("simulate configs/panda-wall.yaml --controller db --set controller_model.model='" + other +
                             "' --set controller_model.tip=panda_link8");
  EXPECT_EQ(belief.status, 2);
  EXPECT_NE(belief.err.find("controller_model.model = " + other + ": must be the same arm as robot.model, joint for joint"),
            std::string::npos) << belief.err;
}

TEST_F(Cli, MuJoCoWritesNoLogFileIntoTheWorkingFolder) {
  // a NaN in an MJCF: MuJoCo 2.2.2 warns, by default into MUJOCO_LOG.TXT where it runs
  std::ofstream(dir_ / "nan.xml") << "<mujoco><worldbody><body name=\"a\"><joint name=\"j\" type=\"hinge\"/>"
                                     "<geom size=\"0.1\" mass=\"nan\"/><site name=\"tip\"/></body></worldbody></mujoco>";
  const fs::path err = dir_ / "stderr";
  const std::string cmd = "cd '" + dir_.string() + "' && '" + cli_under_test() + "' robot nan.xml --site tip >/dev/null 2>'" +
                          err.string() + "' </dev/null";
  const int raw = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(raw)) << raw;
  EXPECT_FALSE(fs::exists(dir_ / "MUJOCO_LOG.TXT"));
  EXPECT_NE(slurp(err).find("impctl: warning: MuJoCo, loading nan.xml: XML contains a 'NaN'"), std::string::npos) << slurp(err);
}

TEST_F(Cli, ASingularArmIsAnErrorInAnalyzeAndTune) {
  // the planar two-link arm cannot move along z: its apparent mass there is no number (rounding
  // gave 6.7e31 kg and "stable: yes"; tune an eps_M box of [-1, 5.7e15])
  const CliRun analyze = run("analyze --robot models/two_link.urdf --tip tip --axis z");
  EXPECT_EQ(analyze.status, 2) << analyze.out;
  EXPECT_NE(analyze.err.find("--axis = z: the arm cannot move along z at q = [0, 0]"), std::string::npos) << analyze.err;
  const CliRun rx = run("analyze --robot models/two_link.urdf --tip tip --axis rx");
  EXPECT_EQ(rx.status, 2) << rx.out;
  EXPECT_NE(rx.err.find("the arm cannot move along rx"), std::string::npos) << rx.err;
  const CliRun ok = run("analyze --robot models/two_link.urdf --tip tip --axis x --at 0.3,1.2");
  EXPECT_EQ(ok.status, 0) << ok.err;
  // the same arm turned a quarter about x (rpy as a URDF writes it): its plane is x-z, and its
  // Jacobian's y row is rounding (1.4e-16), not zero, so that u^T J H^-1 J^T u > 0 would pass
  std::string tilted = slurp(IMPCTL_SOURCE_DIR "/models/two_link.urdf");
  const std::string level = "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>";
  ASSERT_NE(tilted.find(level), std::string::npos);
  tilted.replace(tilted.find(level), level.size(), "<origin xyz=\"0 0 0\" rpy=\"1.5707963267948966 0 0\"/>");
  std::ofstream(dir_ / "tilted.urdf") << tilted;
  const CliRun y = run("analyze --robot '" + (dir_ / "tilted.urdf").string() + "' --tip tip --axis y --at 0.3,1.2");
  EXPECT_EQ(y.status, 2) << y.out;
  EXPECT_NE(y.err.find("--axis = y: the arm cannot move along y at q = [0.3, 1.2]"), std::string::npos) << y.err;
  EXPECT_EQ(y.out.find("plant.mass"), std::string::npos) << y.out;
  const CliRun tune = run("tune --robot models/two_link.urdf --tip tip --axis z");
  EXPECT_EQ(tune.status, 2) << tune.out;
  EXPECT_NE(tune.err.find("--axis = z: the arm cannot move along it anywhere"), std::string::npos) << tune.err;
  // the Panda with its seventh link massless and no tool: H is singular at the start
  std::string urdf = slurp(IMPCTL_SOURCE_DIR "/models/panda.urdf");
  const std::string inertia = "ixx=\"0.012516\" iyy=\"0.010027\" izz=\"0.004815\" ixy=\"-0.000428\" ixz=\"-0.001196\" iyz=\"-0.000741\"";
  ASSERT_NE(urdf.find("<mass value=\"0.735522\"/>"), std::string::npos);
  ASSERT_NE(urdf.find(inertia), std::string::npos);
  urdf.replace(urdf.find("<mass value=\"0.735522\"/>"), 24, "<mass value=\"0\"/>");
  urdf.replace(urdf.find(inertia), inertia.size(), "ixx=\"0\" iyy=\"0\" izz=\"0\" ixy=\"0\" ixz=\"0\" iyz=\"0\"");
  std::ofstream(dir_ / "massless.urdf") << urdf;
  const std::string massless = (dir_ / "massless.urdf").string();
  const CliRun sim = run("simulate configs/panda-wall.yaml --controller db --set tool.mass=0 --set robot.model='" + massless + "'");
  EXPECT_EQ(sim.status, 2) << sim.out;
  EXPECT_NE(sim.err.find("robot.model = " + massless + ": has a singular joint-space inertia H at start.q"), std::string::npos)
      << sim.err;
  // a <mimic> joint is refused, not taken as a joint of its own
  std::string two_link = slurp(IMPCTL_SOURCE_DIR "/models/two_link.urdf");
  const std::string joint2 = "<joint name=\"joint2\" type=\"continuous\">";
  ASSERT_NE(two_link.find(joint2), std::string::npos);
  two_link.insert(two_link.find(joint2) + joint2.size(), "<mimic joint=\"joint1\"/>");
  std::ofstream(dir_ / "mimic.urdf") << two_link;
  const CliRun mimic = run("robot '" + (dir_ / "mimic.urdf").string() + "' --tip tip");
  EXPECT_EQ(mimic.status, 2) << mimic.out;
  EXPECT_NE(mimic.err.find("joint 'joint2' mimics joint 'joint1' (<mimic>): impctl models independent joints only"),
            std::string::npos) << mimic.err;
}
