#pragma once
// The three feedback implementations of impedance control compared by
// Valency & Zacksenhouse (2003).

#include <array>
#include <optional>
#include <string_view>

namespace impctl {

enum class Method {
  kDynamicsBased,       ///< DB-IC (Hogan): inverse dynamics imposes the impedance, Eq. 3
  kPositionBased,       ///< PB-IC (inner/outer): impedance model -> reference -> position loop, Eq. 5
  kInstantaneousModel,  ///< IM-IC: model re-initialised at the measured state each step, Eqs. 16-20
};

inline constexpr std::array<Method, 3> kAllMethods = {Method::kDynamicsBased, Method::kPositionBased,
                                                      Method::kInstantaneousModel};

/// "DB-IC", "PB-IC", "IM-IC": the paper's names.
constexpr std::string_view method_name(Method m) {
  switch (m) {
    case Method::kDynamicsBased: return "DB-IC";
    case Method::kPositionBased: return "PB-IC";
    case Method::kInstantaneousModel: return "IM-IC";
  }
  return "?";
}

/// "db", "pb", "im": the short keys used on the command line and in configs.
constexpr std::string_view method_key(Method m) {
  switch (m) {
    case Method::kDynamicsBased: return "db";
    case Method::kPositionBased: return "pb";
    case Method::kInstantaneousModel: return "im";
  }
  return "?";
}

constexpr std::optional<Method> method_from_key(std::string_view key) {
  for (Method m : kAllMethods) {
    if (method_key(m) == key) return m;
  }
  return std::nullopt;
}

}  // namespace impctl
