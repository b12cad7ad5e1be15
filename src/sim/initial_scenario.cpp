#include "impctl/sim/initial_scenario.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <random>

#include "impctl/robot/inverse_kinematics.hpp"
#include "impctl/robot/task_space_inertia.hpp"

namespace impctl {

namespace {

// J_task with its rotational rows times kRotationLength: its singular values [m]
Eigen::VectorXd scaled_singular_values(const RobotData& d, const TaskAxes& axes) {
  Eigen::MatrixXd J(axes.size(), d.J_WE.cols());
  for (int i = 0; i < axes.size(); ++i) {
    J.row(i) = d.J_WE.row(axes.row(i)) * (axes.row(i) >= 3 ? kRotationLength : 1.0);
  }
  return Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
}

double round_up_two_figures(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return v;
  const double unit = std::pow(10.0, std::floor(std::log10(v)) - 1.0);
  return std::ceil(v / unit - 1e-9) * unit;
}

// the largest principal value of Lambda's block on the rows `rows`
double block_max(const TaskMatrix& lambda, const std::vector<int>& rows) {
  if (rows.empty()) return 0.0;
  Eigen::MatrixXd b(rows.size(), rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows.size(); ++c) b(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = lambda(rows[r], rows[c]);
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(b).eigenvalues().maxCoeff();
}

struct Geometry {
  Eigen::Vector3d approach, slide, wall_point;
  bool ok = false;
};

Geometry task_geometry(const InitialScenarioRequest& req, const Eigen::Vector3d& p_WE) {
  Geometry g;
  if (req.approach_W) {
    g.approach = req.approach_W->normalized();
  } else {
    const Eigen::Vector2d radial(p_WE.x(), p_WE.y());
    if (radial.norm() < 1e-9) return g;
    g.approach = Eigen::Vector3d(radial.x(), radial.y(), 0.0).normalized();
  }
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  g.slide = (std::abs(g.approach.dot(up)) < 0.9 ? up.cross(g.approach) : Eigen::Vector3d::UnitX().cross(g.approach)).normalized();
  g.wall_point = p_WE + req.wall_distance * g.approach;
  g.ok = true;
  return g;
}

// every point of x_0's path reached from q by the IK within the ranges, well conditioned
bool carries_the_task(const InitialScenarioRequest& req, const JointVector& q, const Geometry& g, double sigma_start,
                      RobotData& scratch) {
  const RobotModel& model = *req.robot;
  model.compute_kinematics(q, scratch);
  const Eigen::Isometry3d start = scratch.X_WE;
  DlsSettings s;
  s.tolerance = 1e-10;
  s.max_iterations = 200;
  s.lower = JointVector(model.joint_count());
  s.upper = JointVector(model.joint_count());
  for (int i = 0; i < model.joint_count(); ++i) {
    s.lower(i) = model.joints()[static_cast<std::size_t>(i)].position_min;
    s.upper(i) = model.joints()[static_cast<std::size_t>(i)].position_max;
  }
  const Eigen::Vector3d inside = start.translation() + (req.wall_distance + req.depth) * g.approach;
  std::vector<Eigen::Vector3d> path;
  constexpr int kSteps = 8;
  for (int k = 1; k <= kSteps; ++k) path.push_back(start.translation() + (inside - start.translation()) * k / kSteps);
  for (int k = 1; k <= kSteps; ++k) path.push_back(inside + g.slide * (req.slide_length * k / kSteps));
  JointVector seed = q;
  for (const Eigen::Vector3d& p : path) {
    Eigen::Isometry3d X = start;
    X.translation() = p;
    const IkResult r = inverse_kinematics_dls(model, req.axes, req.axes.coordinates(X), seed, s, scratch);
    if (r.status != IkStatus::kOk) return false;
    model.compute_kinematics(r.q, scratch);
    if (scaled_singular_values(scratch, req.axes).minCoeff() < 0.5 * sigma_start) return false;
    seed = r.q;
  }
  return true;
}

bool within_ranges(const RobotModel& model, const JointVector& q) {
  for (int i = 0; i < model.joint_count(); ++i) {
    const JointInfo& j = model.joints()[static_cast<std::size_t>(i)];
    if (!(q(i) >= j.position_min && q(i) <= j.position_max)) return false;
  }
  return true;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

ParamErrors InitialScenarioRequest::validate(const std::string& prefix) const {
  ParamErrors errors;
  ParamChecker check(errors);
  if (!robot) check.fail("model", "(none)", "must name a robot model");
  bool x = false, y = false, z = false;
  for (int i = 0; i < axes.size(); ++i) {
    x = x || axes.row(i) == 0;
    y = y || axes.row(i) == 1;
    z = z || axes.row(i) == 2;
  }
  if (!(x && y && z) || !axes.unsupported_reason().empty()) {
    check.fail(prefix + "task", axes.to_string(), "must be x,y,z or x,y,z,rx,ry,rz (the wall task moves in 3-D)");
  }
  if (approach_W && !(approach_W->allFinite() && approach_W->norm() > 1e-9)) {
    check.fail(prefix + "wall-axis", "(vector)", "must be a finite direction");
  }
  check.positive(prefix + "wall-distance", wall_distance, "m");
  check.positive(prefix + "depth", depth, "m");
  check.nonnegative(prefix + "slide", slide_length, "m");
  check.positive(prefix + "frequency", natural_frequency, "rad/s");
  check.positive(prefix + "damping-ratio", damping_ratio, "");
  check.positive(prefix + "inner-loop-ratio", inner_loop_ratio, "");
  if (candidates < 1 || candidates > 100000) {
    check.fail(prefix + "candidates", std::to_string(candidates), "must be within [1, 100000]");
  }
  return errors;
}

std::optional<InitialScenario> make_initial_scenario(const InitialScenarioRequest& req, ParamErrors& errors,
                                                     const std::string& prefix) {
  const std::size_t before = errors.size();
  for (const ParamError& e : req.validate(prefix)) errors.push_back(e);
  if (errors.size() > before) return std::nullopt;
  const RobotModel& model = *req.robot;
  const int n = model.joint_count();
  if (n < req.axes.size()) {
    errors.push_back({prefix + "task", req.axes.to_string(),
                      "needs at least " + std::to_string(req.axes.size()) + " joints; " + model.source() + " has " +
                          std::to_string(n)});
    return std::nullopt;
  }
  RobotData d = model.make_data();
  struct Candidate {
    JointVector q;
    double score;
    std::string rule;
  };
  std::vector<Candidate> candidates;
  // the file's own poses first: "home", then the others in the file's order
  std::vector<NamedPose> named = req.poses;
  std::stable_sort(named.begin(), named.end(),
                   [](const NamedPose& a, const NamedPose& b) { return lower(a.name) == "home" && lower(b.name) != "home"; });
  for (const NamedPose& pose : named) {
    if (pose.q.size() != n || !pose.q.allFinite() || !within_ranges(model, pose.q)) continue;
    model.compute_kinematics(pose.q, d);
    candidates.push_back({pose.q, scaled_singular_values(d, req.axes).minCoeff(),
                          "the file's named pose '" + pose.name + "'"});
  }
  const std::size_t named_count = candidates.size();
  // the rule's poses, best first
  std::mt19937 rng(req.seed);
  JointVector mid(n), half(n);
  for (int i = 0; i < n; ++i) {
    const JointInfo& j = model.joints()[static_cast<std::size_t>(i)];
    const bool bounded = std::isfinite(j.position_min) && std::isfinite(j.position_max);
    mid(i) = bounded ? 0.5 * (j.position_min + j.position_max) : 0.0;
    half(i) = std::min(bounded ? 0.25 * (j.position_max - j.position_min) : M_PI / 2, M_PI / 2);
  }
  std::vector<Candidate> ruled;
  for (int k = 0; k < req.candidates; ++k) {
    JointVector q(n);
    // to 1e-4 rad, as the scenario file writes it: the pose chosen is the pose run
    for (int i = 0; i < n; ++i) {
      q(i) = std::round(1e4 * (mid(i) + half(i) * std::uniform_real_distribution<double>(-1.0, 1.0)(rng))) / 1e4;
    }
    model.compute_kinematics(q, d);
    const Eigen::Vector3d p = d.X_WE.translation();
    if (Eigen::Vector2d(p.x(), p.y()).norm() < req.min_reach || p.z() <= 0.0) continue;
    ruled.push_back({q, scaled_singular_values(d, req.axes).minCoeff(), ""});
  }
  std::stable_sort(ruled.begin(), ruled.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  int tried = 0;
  for (Candidate& c : ruled) {
    c.rule = "the most manipulable pose of " + std::to_string(req.candidates) +
             " seeded poses near mid-range that carries the task (rank " + std::to_string(++tried) +
             " by J_task's smallest singular value)";
  }
  candidates.insert(candidates.end(), ruled.begin(), ruled.end());
  for (std::size_t k = 0; k < candidates.size() && k < named_count + 50; ++k) {
    const Candidate& c = candidates[k];
    model.compute_kinematics(c.q, d);
    const Geometry g = task_geometry(req, d.X_WE.translation());
    if (!g.ok || c.score <= 0.0 || !carries_the_task(req, c.q, g, c.score, d)) continue;
    InitialScenario s;
    s.q_start = c.q;
    s.start_rule = c.rule;
    model.compute(c.q, JointVector::Zero(n), d);
    const Eigen::VectorXd sv = scaled_singular_values(d, req.axes);
    s.sigma_min = sv.minCoeff();
    s.sigma_max = sv.maxCoeff();
    s.X_WE = d.X_WE;
    s.approach_W = g.approach;
    s.slide_W = g.slide;
    s.wall_point_W = g.wall_point;
    const TaskSpaceInertia inertia = task_space_inertia(d, req.axes);
    std::vector<int> translation, rotation;
    for (int i = 0; i < req.axes.size(); ++i) (req.axes.row(i) < 3 ? translation : rotation).push_back(i);
    s.lambda_translation = block_max(inertia.lambda, translation);
    s.lambda_rotation = block_max(inertia.lambda, rotation);
    s.mass_translation = round_up_two_figures(s.lambda_translation);
    s.mass_rotation = round_up_two_figures(s.lambda_rotation);
    s.inner_loop_frequency = req.inner_loop_ratio * req.natural_frequency;
    s.redundant = n > req.axes.size();
    return s;
  }
  errors.push_back({"model", model.source(),
                    "no pose of the file's or of the rule's " + std::to_string(req.candidates) +
                        " carries the task (approach, depth and slide within the joints' ranges, away from "
                        "singularities): give a shorter --slide or --wall-distance, or another --wall-axis"});
  return std::nullopt;
}

}  // namespace impctl
