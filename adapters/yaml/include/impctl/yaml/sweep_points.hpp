#pragma once
// The points of `impctl sweep --points FILE`: a list of scenario variants instead of a grid. The
// file is a YAML sequence, one mapping a point, from dotted scenario keys to values (any value a
// --set takes: numbers, names, vectors), with an optional `label`:
//
//   - label: the scenario as shipped           # no keys: the file's own values
//   - label: elbow down
//     start.elbow: down
//   - label: point masses at the distal joints
//     robot.link1_com_ratio: 1
//     robot.link1_gyration_ratio: 0
//
// A key a point leaves out keeps the scenario's value. The claims matrix (python/impctl/claims.py)
// writes its one-at-a-time variants and its random combinations this way.
//
// Bounds: a points file is a config (detail::kMaxConfigBytes of text, kMaxConfigNodes nodes).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "impctl/param_error.hpp"
#include "impctl/yaml/overrides.hpp"

namespace impctl::yaml {

struct SweepPoint {
  std::string label;             ///< "" when the point has none
  std::vector<Override> values;  ///< in the file's order
};

struct SweepPoints {
  std::string path;                 ///< as given
  std::uint64_t digest = 0;         ///< FNV-1a of the file's bytes: a resumed sweep's file must be the same
  std::vector<SweepPoint> points;   ///< 1 or more
  std::vector<std::string> keys;    ///< every key any point sets, in order of first appearance
};

/// Reads and checks the file's shape (a non-empty sequence of mappings of scalar keys; `label` a
/// scalar; no key twice in a point). Errors name `--points`, the point (1-based) and the key; the
/// keys and values themselves are checked when the sweep loads each point into its scenario.
std::optional<SweepPoints> load_sweep_points(const std::string& path, ParamErrors& errors);
std::optional<SweepPoints> parse_sweep_points(const std::string& text, const std::string& path, ParamErrors& errors);

/// The value of `key` at a point, as YAML text ("" when the point leaves it out).
std::string point_value(const SweepPoint& point, const std::string& key);

}  // namespace impctl::yaml
