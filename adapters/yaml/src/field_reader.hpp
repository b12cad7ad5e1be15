#pragma once
// The readers of a config file's values (numbers, matrices, per-joint and per-coordinate lists,
// points of W), shared by the scenario loaders; every problem names the field. Internal to the
// YAML adapter.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <utility>

#include "impctl/numeric/discretize.hpp"
#include "impctl/param_error.hpp"
#include "impctl/robot/task_axes.hpp"
#include "yaml_util.hpp"

namespace impctl::yaml::detail {

// Reads one field's value; every problem names the field.
struct FieldReader {
  FieldReader(ParamErrors& e, std::string k) : errors(e), key(std::move(k)) {}
  ParamErrors& errors;
  std::string key;

  void fail(const YAML::Node& node, const std::string& constraint) { errors.push_back({key, describe(node), constraint}); }

  bool number(const YAML::Node& n, double& out) {
    double v = 0.0;
    if (!n.IsScalar() || !scalar_to_double(n.Scalar(), v)) {
      fail(n, "must be a number");
      return false;
    }
    out = v;
    return true;
  }
  bool integer(const YAML::Node& n, int& out) {
    double v = 0.0;
    if (!n.IsScalar() || !scalar_to_double(n.Scalar(), v) || !std::isfinite(v) || v != std::floor(v) || std::abs(v) > 1e9) {
      fail(n, "must be an integer");
      return false;
    }
    out = static_cast<int>(v);
    return true;
  }
  bool boolean(const YAML::Node& n, bool& out) {
    if (n.IsScalar() && (n.Scalar() == "true" || n.Scalar() == "false")) {
      out = n.Scalar() == "true";
      return true;
    }
    fail(n, "must be true or false");
    return false;
  }
  bool vec2(const YAML::Node& n, Eigen::Vector2d& out) {
    double a = 0.0, b = 0.0;
    if (n.IsSequence() && n.size() == 2 && n[0].IsScalar() && n[1].IsScalar() && scalar_to_double(n[0].Scalar(), a) &&
        scalar_to_double(n[1].Scalar(), b)) {
      out = Eigen::Vector2d(a, b);
      return true;
    }
    fail(n, "must be a pair of numbers [a, b]");
    return false;
  }
  // exactly `size` numbers; no error of its own
  bool numbers(const YAML::Node& n, int size, Eigen::VectorXd& out) {
    if (!n.IsSequence() || static_cast<int>(n.size()) != size) return false;
    out.resize(size);
    for (int i = 0; i < size; ++i) {
      if (!n[i].IsScalar() || !scalar_to_double(n[i].Scalar(), out(i))) return false;
    }
    return true;
  }
  // a size x size matrix: a number (times I), a diagonal [a, b, ...] or full rows [[a, b], [c, d]]
  template <typename Matrix>
  bool matrix(const YAML::Node& n, int size, Matrix& out) {
    double a = 0.0;
    if (n.IsScalar() && scalar_to_double(n.Scalar(), a)) {
      out = a * Matrix::Identity(size, size);
      return true;
    }
    Eigen::VectorXd row;
    if (n.IsSequence() && numbers(n, size, row)) {
      out = Matrix(row.asDiagonal());
      return true;
    }
    if (n.IsSequence() && static_cast<int>(n.size()) == size) {
      Matrix m(size, size);
      bool ok = true;
      for (int i = 0; ok && i < size; ++i) {
        ok = numbers(n[i], size, row);
        if (ok) m.row(i) = row.transpose();
      }
      if (ok) {
        out = m;
        return true;
      }
    }
    const std::string k = std::to_string(size);
    fail(n, "must be a " + k + " x " + k + " matrix: a number (times I), a diagonal of " + k + " numbers or " + k +
                " rows of " + k + " numbers");
    return false;
  }
  // a number for each of `size` joints, or one per joint
  bool per_joint(const YAML::Node& n, int size, JointVector& out) {
    double a = 0.0;
    if (n.IsScalar() && scalar_to_double(n.Scalar(), a)) {
      out = JointVector::Constant(size, a);
      return true;
    }
    Eigen::VectorXd v;
    if (numbers(n, size, v)) {
      out = v;
      return true;
    }
    fail(n, "must be a number (every joint) or a list of " + std::to_string(size) + " (one per joint)");
    return false;
  }
  // one number per task coordinate
  bool task_vector(const YAML::Node& n, int size, TaskVector& out) {
    Eigen::VectorXd v;
    if (numbers(n, size, v)) {
      out = v;
      return true;
    }
    fail(n, "must be a list of " + std::to_string(size) + " numbers (one per task coordinate)");
    return false;
  }
  // a point or direction in W: [x, y, z], or [x, y] in the plane z = 0
  bool in_world(const YAML::Node& n, Eigen::Vector3d& out) {
    Eigen::VectorXd v;
    if (numbers(n, 3, v)) {
      out = v;
      return true;
    }
    if (numbers(n, 2, v)) {
      out = Eigen::Vector3d(v(0), v(1), 0.0);
      return true;
    }
    fail(n, "must be [x, y, z] in the world frame W (or [x, y]: z = 0)");
    return false;
  }
  bool text(const YAML::Node& n, std::string& out) {
    if (!n.IsScalar() || n.Scalar().empty()) {
      fail(n, "must be a name or a path (text)");
      return false;
    }
    out = n.Scalar();
    return true;
  }
  bool scheme(const YAML::Node& n, IntegrationScheme& out) {
    const auto v = n.IsScalar() ? scheme_from_key(n.Scalar()) : std::nullopt;
    if (!v) {
      fail(n, "must be one of euler, semi_implicit_euler, rk4, exact");
      return false;
    }
    out = *v;
    return true;
  }
};

/// [a, b, c]: a vector as a YAML flow list (format_number for each entry)
inline std::string yaml_list(const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) text += (i ? ", " : "") + format_number(v(i));
  return text + "]";
}

/// a matrix as the loaders read it: a diagonal one as its diagonal, any other as its rows
inline std::string yaml_matrix(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  const Eigen::MatrixXd d = m;
  if (d.isApprox(Eigen::MatrixXd(d.diagonal().asDiagonal()), 0.0)) return yaml_list(d.diagonal());
  std::string text = "[";
  for (Eigen::Index i = 0; i < d.rows(); ++i) text += (i ? ", " : "") + yaml_list(d.row(i).transpose());
  return text + "]";
}

}  // namespace impctl::yaml::detail
