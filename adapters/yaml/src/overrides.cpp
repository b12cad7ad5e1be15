#include "impctl/yaml/overrides.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace impctl::yaml {

namespace {
bool parse_double(std::string_view text, double& out) {
  if (text.empty()) return false;
  if (text.front() == '+') text.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}
bool parse_int(std::string_view text, int& out) {
  if (text.empty()) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}
}  // namespace

std::optional<Override> parse_override(std::string_view text, std::string_view flag, ParamErrors& errors) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    errors.push_back({std::string(flag), "'" + std::string(text) + "'", "expected KEY=VALUE, e.g. impedance.damping=400"});
    return std::nullopt;
  }
  return Override{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

std::optional<SweepSpec> parse_sweep(std::string_view text, ParamErrors& errors, std::string_view flag) {
  const std::string shown = "'" + std::string(text) + "'";
  const char* expected = "expected NAME=START:STOP:COUNT with finite START, STOP and an integer COUNT in [1, 1000000], e.g. eps_B=-0.8:0.8:161";
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    errors.push_back({std::string(flag), shown, expected});
    return std::nullopt;
  }
  SweepSpec spec;
  spec.name = std::string(text.substr(0, eq));
  std::string_view rest = text.substr(eq + 1);
  const auto c1 = rest.find(':');
  const auto c2 = c1 == std::string_view::npos ? c1 : rest.find(':', c1 + 1);
  if (c2 == std::string_view::npos || rest.find(':', c2 + 1) != std::string_view::npos ||
      !parse_double(rest.substr(0, c1), spec.start) || !parse_double(rest.substr(c1 + 1, c2 - c1 - 1), spec.stop) ||
      !parse_int(rest.substr(c2 + 1), spec.count) || !std::isfinite(spec.start) || !std::isfinite(spec.stop) ||
      spec.count < 1 || spec.count > 1000000) {
    errors.push_back({std::string(flag), shown, expected});
    return std::nullopt;
  }
  if (spec.name == "eps_M" || spec.name == "eps_B" || spec.name == "eps_K") {
    spec.key = "errors." + spec.name;
  } else {
    spec.key = spec.name;
  }
  return spec;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> nearest(std::string_view name, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (!best || d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  // a typo, not a different word: at most a third of the name changed
  if (best && best_distance * 3 <= std::max<std::size_t>(name.size(), 3)) return best;
  return std::nullopt;
}

}  // namespace impctl::yaml
