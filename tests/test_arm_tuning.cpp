// Tuning on a real arm and on a contact scenario, as library functions: the apparent mass
// against the planar arm's closed forms and against task_space_inertia, the region and the
// thinning, each axis's 1-D problem (the eps_M box compounded; a constant-mass arm gives the
// 1-D problem itself), the scenario's problem from its run against a second computation, and the
// impctl.tune/1 documents of both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "impctl/analysis1d/arm_tuning.hpp"
#include "impctl/analysis1d/contact_tuning.hpp"
#include "impctl/json/tune_json.hpp"
#include "impctl/robot/linear_axis.hpp"
#include "impctl/robot/planar_two_link.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/robot/task_space_inertia.hpp"
#include "impctl/yaml/scenario_tuning.hpp"

namespace impctl {
namespace {

// 1 / (u^T J H^-1 J^T u) for the planar arm by hand: its Jacobian and the 2 x 2 inverse
double planar_mass_by_hand(const PlanarTwoLinkParams& p, double q1, double q2, double ux, double uy) {
  const PlanarTwoLink arm(p);
  const JointMatrix h = arm.inertia((JointVector(2) << q1, q2).finished());
  const double l1 = p.link1_length, l2 = p.link2_length;
  const double s1 = std::sin(q1), c1 = std::cos(q1), s12 = std::sin(q1 + q2), c12 = std::cos(q1 + q2);
  // J^T u, J = [[-l1 s1 - l2 s12, -l2 s12], [l1 c1 + l2 c12, l2 c12]]
  const double a = (-l1 * s1 - l2 * s12) * ux + (l1 * c1 + l2 * c12) * uy;
  const double b = -l2 * s12 * ux + l2 * c12 * uy;
  const double det = h(0, 0) * h(1, 1) - h(0, 1) * h(1, 0);
  // [a b] H^-1 [a b]^T with H^-1 = [[h11, -h01], [-h10, h00]] / det
  const double mobility = (a * a * h(1, 1) - 2.0 * a * b * h(0, 1) + b * b * h(0, 0)) / det;
  return 1.0 / mobility;
}

TEST(ApparentMass, IsThePlanarArmsClosedFormAndTheOneAxisTasksLambda) {
  const PlanarTwoLinkParams p;
  const PlanarTwoLinkModel model(p);
  RobotData d = model.make_data();
  const JointVector rest = JointVector::Zero(2);
  for (const auto& [q1, q2] : std::vector<std::pair<double, double>>{{0.3, 1.2}, {-0.4, 2.0}, {1.0, -0.7}}) {
    model.compute((JointVector(2) << q1, q2).finished(), rest, d);
    const double x = apparent_mass(d, axis_direction(TaskAxis::kX));
    EXPECT_NEAR(x, planar_mass_by_hand(p, q1, q2, 1.0, 0.0), 1e-12 * x);
    EXPECT_NEAR(x, task_space_inertia(d, *TaskAxes::parse("x")).lambda(0, 0), 1e-12 * x);
    // any direction of the plane
    SpatialVector u = SpatialVector::Zero();
    u.head<3>() = Eigen::Vector3d(0.6, 0.8, 0.0);
    const double along = apparent_mass(d, u);
    EXPECT_NEAR(along, planar_mass_by_hand(p, q1, q2, 0.6, 0.8), 1e-12 * along);
  }
}

TEST(ApparentMass, IsNotANumberWhereTheArmCannotMoveAlongTheDirection) {
  const PlanarTwoLinkModel model{PlanarTwoLinkParams{}};
  RobotData d = model.make_data();
  const JointVector rest = JointVector::Zero(2);
  model.compute((JointVector(2) << 0.3, 1.2).finished(), rest, d);
  EXPECT_TRUE(std::isnan(apparent_mass(d, axis_direction(TaskAxis::kZ))));  // out of its plane
  EXPECT_TRUE(std::isfinite(apparent_mass(d, axis_direction(TaskAxis::kRz))));
  // all but stretched out (q2 = 1e-12): the motion along the arm is 1e-12 of the rest, a mass of
  // 1e24 kg, which is no mass the arm has (rounding leaves the same at q2 = 0 on other arms)
  const double q1 = 0.4;
  model.compute((JointVector(2) << q1, 1e-12).finished(), rest, d);
  SpatialVector radial = SpatialVector::Zero();
  radial.head<3>() = Eigen::Vector3d(std::cos(q1), std::sin(q1), 0.0);
  EXPECT_TRUE(std::isnan(apparent_mass(d, radial)));
  SpatialVector across = SpatialVector::Zero();
  across.head<3>() = Eigen::Vector3d(-std::sin(q1), std::cos(q1), 0.0);
  EXPECT_TRUE(std::isfinite(apparent_mass(d, across)));
}

TEST(ApparentMass, TheRangeSkipsWhatIsNotAMass) {
  ApparentMassRange r;
  EXPECT_TRUE(std::isnan(r.geometric_mean()));
  EXPECT_TRUE(r.add(2.0));
  EXPECT_FALSE(r.add(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(r.add(-1.0));
  EXPECT_TRUE(r.add(8.0));
  EXPECT_TRUE(r.add(4.0));
  EXPECT_EQ(r.count, 3);
  EXPECT_EQ(r.min, 2.0);
  EXPECT_EQ(r.max, 8.0);
  EXPECT_NEAR(r.geometric_mean(), 4.0, 1e-15);           // (2 8 4)^(1/3)
  EXPECT_NEAR(r.extremes_geometric_mean(), 4.0, 1e-15);  // sqrt(2 8)
}

// two prismatic joints along x and y with limits, unit mass each: a region's clamping is seen
class LimitedXY final : public RobotModel {
 public:
  LimitedXY()
      : RobotModel({JointInfo{"x", JointType::kPrismatic, -0.5, 0.5}, JointInfo{"y", JointType::kPrismatic, 0.0, 1.0}},
                   {BodyInfo{"carriage", 2.0, Eigen::Vector3d::Zero()}}, "base", "carriage", Eigen::Vector3d::Zero(),
                   "two limited axes") {}

 protected:
  void do_compute_kinematics(RobotData& d) const noexcept override {
    d.X_WE.setIdentity();
    d.X_WE.translation().head<2>() = d.q.head<2>();
    d.J_WE.setZero();
    d.J_WE(0, 0) = d.J_WE(1, 1) = 1.0;
  }
  void do_compute(RobotData& d) const noexcept override {
    do_compute_kinematics(d);
    d.V_WE = d.J_WE * d.qdot;
    d.Jdot_qdot_WE.setZero();
    d.H.setIdentity();
    d.h.setZero();
  }
};

TEST(ArmTuning, TheRegionStartsAtItsCentreAndKeepsEachJointInRangeAndWithinTheSpread) {
  const LimitedXY model;
  const JointVector centre = (JointVector(2) << 0.1, 0.95).finished();
  const analysis1d::ArmRegion region{centre, 0.2, 300};
  const auto q = analysis1d::region_configurations(model, region);
  ASSERT_EQ(q.size(), 300u);
  EXPECT_EQ(q[0], centre);
  int clamped = 0;
  std::set<double> seen;
  for (const JointVector& c : q) {
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(std::abs(c(i) - centre(i)), 0.2 + 1e-15);
      EXPECT_GE(c(i), model.joints()[static_cast<std::size_t>(i)].position_min);
      EXPECT_LE(c(i), model.joints()[static_cast<std::size_t>(i)].position_max);
    }
    clamped += c(1) == 1.0 ? 1 : 0;
    seen.insert(c(0));
  }
  // the centre is 0.05 from y's limit and the spread 0.2: about 3/8 of the draws are clamped
  EXPECT_GT(clamped, 60);
  EXPECT_LT(clamped, 170);
  EXPECT_GT(seen.size(), 250u);  // draws, not copies
  EXPECT_EQ(analysis1d::region_configurations(model, region), q);  // seeded
  const ParamErrors bad = analysis1d::validate(analysis1d::ArmRegion{centre, -1.0, 0}, "--");
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_EQ(bad[0].field, "--spread");
  EXPECT_EQ(bad[1].field, "--samples");
}

TEST(ArmTuning, ThinningKeepsTheFirstAndTheLastAndSpacesTheRest) {
  std::vector<JointVector> all;
  for (int k = 0; k < 11; ++k) all.push_back((JointVector(1) << k).finished());
  const auto three = analysis1d::evenly_thinned(all, 3);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_EQ(three[0](0), 0.0);
  EXPECT_EQ(three[1](0), 5.0);
  EXPECT_EQ(three[2](0), 10.0);
  EXPECT_EQ(analysis1d::evenly_thinned(all, 1)[0](0), 0.0);
  EXPECT_EQ(analysis1d::evenly_thinned(all, 20).size(), 11u);
}

// a constant-mass arm (the paper's 1-D manipulator as a robot): its problem is the 1-D one with
// that mass, the box as given, and the designs those of the 1-D tuner
TEST(ArmTuning, AConstantMassArmIsTheOneDimensionalProblem) {
  const analysis1d::Params p = analysis1d::paper_example();
  const LinearAxis axis(LinearAxisParams{p.plant.mass * 1.5, 0.0, 0.0});
  analysis1d::TuneSettings s;
  s.box.eps_m = {-0.2, 0.3};
  s.grid = 9;
  const analysis1d::ArmRegion region{JointVector::Zero(1), 0.5, 20};
  ParamErrors errors;
  auto problems = analysis1d::arm_axis_problems(axis, analysis1d::region_configurations(axis, region),
                                                {TaskAxis::kX, TaskAxis::kY}, p, s, "here", errors);
  ASSERT_EQ(problems.size(), 1u);  // y: the axis moves along x only
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "--axis");
  EXPECT_EQ(errors[0].value, "y");
  const analysis1d::ArmAxisTuning& x = problems[0];
  EXPECT_EQ(x.mass.count, 20);
  EXPECT_DOUBLE_EQ(x.params.plant.mass, p.plant.mass * 1.5);
  EXPECT_NEAR(x.settings.box.eps_m.lower, -0.2, 1e-15);
  EXPECT_NEAR(x.settings.box.eps_m.upper, 0.3, 1e-15);
  analysis1d::Params direct = p;
  direct.plant.mass = p.plant.mass * 1.5;
  const analysis1d::Design one = analysis1d::tune(direct, Method::kPositionBased, s);
  const auto tuned = analysis1d::tune_methods(x.params, x.settings, {Method::kPositionBased});
  ASSERT_EQ(tuned.designs.size(), 1u);
  EXPECT_EQ(tuned.designs[0].gains.p_gain, one.gains.p_gain);
  EXPECT_EQ(tuned.designs[0].gains.d_gain, one.gains.d_gain);
}

// the spread of the mass compounds the given eps_M (arm_tuning.hpp's formula), checked at the
// box's ends: the controller's belief m_nom against the lightest and the heaviest configuration
TEST(ArmTuning, TheMassSpreadCompoundsTheGivenBox) {
  const PlanarTwoLinkModel model{PlanarTwoLinkParams{}};
  const std::vector<JointVector> q{(JointVector(2) << 0.3, 1.2).finished(), (JointVector(2) << 0.3, 2.2).finished(),
                                   (JointVector(2) << 0.3, 0.6).finished()};
  analysis1d::TuneSettings s;
  s.box.eps_m = {-0.1, 0.2};
  ParamErrors errors;
  const auto problems =
      analysis1d::arm_axis_problems(model, q, {TaskAxis::kX}, analysis1d::paper_example(), s, "here", errors);
  ASSERT_TRUE(errors.empty());
  const auto& a = problems.at(0);
  RobotData d = model.make_data();
  std::vector<double> m;
  for (const auto& c : q) {
    model.compute(c, JointVector::Zero(2), d);
    m.push_back(planar_mass_by_hand(PlanarTwoLinkParams{}, c(0), c(1), 1.0, 0.0));
  }
  const double lo = *std::min_element(m.begin(), m.end()), hi = *std::max_element(m.begin(), m.end());
  const double nominal = std::sqrt(lo * hi);
  EXPECT_NEAR(a.params.plant.mass, nominal, 1e-12 * nominal);
  // the believed m_nom is (1 + eps) times the true m: eps = m_nom (1 + e) / m - 1 at each end
  EXPECT_NEAR(a.settings.box.eps_m.lower, 0.9 * nominal / hi - 1.0, 1e-12);
  EXPECT_NEAR(a.settings.box.eps_m.upper, 1.2 * nominal / lo - 1.0, 1e-12);
  EXPECT_LT(a.settings.box.eps_m.lower, -0.1);
  EXPECT_GT(a.settings.box.eps_m.upper, 0.2);
  // the Pareto limit keeps the estimated mass positive: eps_M's lower end at -1 exactly there
  const double limit = analysis1d::pareto_limit(a.settings.box);
  EXPECT_NEAR(analysis1d::scaled_box(a.settings.box, limit).eps_m.lower, -1.0, 1e-12);
  EXPECT_EQ(analysis1d::pareto_factors(4, 2.0), (std::vector<double>{0.5, 1.0, 1.5, 2.0}));
}

// the scenario's problem from its nominal run: the mass range against task_space_inertia at
// every configuration the run kept (all of them, below kMaxConfigurations), the impedance along
// the normal, the sampling the scenario's
TEST(ContactTuning, TheScenariosProblemIsItsRunsApparentMassAndItsImpedanceAlongTheNormal) {
  ParamErrors errors;
  const std::string path = std::string(IMPCTL_SOURCE_DIR) + "/configs/paper-2d-nominal.yaml";
  const auto run = yaml::run_normal_problem(path, {{"simulation.duration", "1.2"}}, errors);
  ASSERT_TRUE(run) << (errors.empty() ? std::string() : errors[0].message());
  const analysis1d::NormalProblem& n = run->problem;
  EXPECT_EQ(n.mass.count, 1201);
  ASSERT_EQ(run->configurations.size(), 1201u);
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0, log_sum = 0.0;
  RobotData d = run->plant->make_data();
  for (const JointVector& q : run->configurations) {
    run->plant->compute(q, JointVector::Zero(2), d);
    const double m = task_space_inertia(d, *TaskAxes::parse("x")).lambda(0, 0);
    lo = std::min(lo, m);
    hi = std::max(hi, m);
    log_sum += std::log(m);
  }
  EXPECT_NEAR(n.mass.min, lo, 1e-12 * lo);
  EXPECT_NEAR(n.mass.max, hi, 1e-12 * hi);
  EXPECT_NEAR(n.mass.geometric_mean(), std::exp(log_sum / 1201.0), 1e-12 * hi);
  EXPECT_EQ(n.impedance_mass, 100.0);
  EXPECT_EQ(n.impedance_stiffness, 62500.0);
  EXPECT_EQ(n.period, 0.001);
  const analysis1d::Params p = analysis1d::normal_params(n);
  EXPECT_EQ(p.plant.mass, n.mass.geometric_mean());
  EXPECT_EQ(p.plant.damping, 0.0);
  EXPECT_EQ(p.plant.stiffness, 0.0);
  analysis1d::TuneSettings search;
  search.grid = 7;
  const analysis1d::TuneSettings s = analysis1d::normal_settings(n, {-0.2, 0.4}, search, 0.99);
  EXPECT_TRUE(s.requirement.sampled);
  EXPECT_EQ(s.requirement.sampling.period, 0.001);
  EXPECT_EQ(s.requirement.max_radius, 0.99);
  EXPECT_EQ(s.box.eps_m.upper, 0.4);
  EXPECT_EQ(s.box.eps_b.upper, 0.0);
  EXPECT_EQ(s.grid, 7);
}

TEST(ContactTuning, ARequestIsCheckedBeforeAnyRun) {
  yaml::ContactTuningRequest r;
  r.scenario_path = "does-not-matter.yaml";
  r.validate = 1;
  r.jobs = -1;
  r.contact_tolerance = 0.0;
  ParamErrors errors;
  EXPECT_FALSE(yaml::tune_contact_scenario(r, errors));
  std::set<std::string> fields;
  for (const auto& e : errors) fields.insert(e.field);
  EXPECT_EQ(fields, (std::set<std::string>{"--validate", "--jobs", "--contact-tolerance", "--uncertainty"}));
}

TEST(ContactTuning, TheDesignsAreTheScenariosKeysAndTheDocumentSaysSo) {
  analysis1d::Design db, pb, im, none;
  db.method = Method::kDynamicsBased;
  db.found = true;
  pb.method = Method::kPositionBased;
  pb.found = true;
  pb.gains = {2500.0, 70.0};
  im.method = Method::kInstantaneousModel;
  im.found = true;
  im.gains = {900.0, 30.0};
  im.im_step = 0.002;
  none.method = Method::kPositionBased;  // not found: no keys
  const auto keys = analysis1d::design_keys({db, pb, im, none});
  const std::vector<std::pair<std::string, std::string>> want{
      {"pb.p_gain", "2500"}, {"pb.d_gain", "70"}, {"im.p_gain", "900"}, {"im.d_gain", "30"}, {"im.integration_step", "0.002"}};
  EXPECT_EQ(keys, want);

  analysis1d::ContactTuning t;
  t.problem.scenario = "s.yaml";
  t.problem.arm = "arm";
  t.problem.mass.add(2.0);
  t.problem.mass.add(8.0);
  t.params = analysis1d::normal_params(t.problem);
  t.designs = {db, pb, im};
  t.keys = keys;
  nlohmann::json j = io::tune_scenario_json(t);
  EXPECT_EQ(j["schema"], "impctl.tune/1");
  EXPECT_EQ(j["scenario"]["mass_nominal"], 4.0);
  EXPECT_EQ(j["scenario"]["configurations"], 2);
  EXPECT_EQ(j["problem"]["plant"]["mass"], 4.0);
  EXPECT_EQ(j["scenario_keys"]["im.integration_step"], 0.002);
  EXPECT_FALSE(j.contains("validation"));
  analysis1d::ContactValidation v;
  v.complete = false;
  v.methods.resize(3);
  v.nominal_configured = {1e-3, std::nan(""), 2e-3};
  v.nominal_tuned = {1e-3, 5e-4, std::nan("")};
  t.validation = v;
  j = io::tune_scenario_json(t);
  EXPECT_FALSE(j["validation"]["complete"].get<bool>());
  EXPECT_TRUE(j["validation"]["nominal"][1]["rms_impedance_error_configured"].is_null());
  EXPECT_TRUE(j["validation"]["nominal"][2]["rms_impedance_error_tuned"].is_null());
  EXPECT_EQ(j["validation"]["nominal"][1]["rms_impedance_error_tuned"], 5e-4);

  analysis1d::ArmAxisTuning a;
  a.axis = TaskAxis::kRz;
  a.mass = t.problem.mass;
  a.params.plant.mass = 4.0;
  const nlohmann::json arm = io::tune_arm_json("my.urdf", "", {a});
  EXPECT_EQ(arm["robot"], "my.urdf");
  EXPECT_FALSE(arm.contains("along"));
  EXPECT_EQ(arm["axes"][0]["axis"], "rz");
  EXPECT_EQ(arm["axes"][0]["mass_min"], 2.0);
  EXPECT_EQ(arm["axes"][0]["configurations"], 2);
}

}  // namespace
}  // namespace impctl
