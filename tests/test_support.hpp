#pragma once
// Shared test helpers: seeded random parameters (and, through tolerances.hpp, the named tolerances).

#include <random>

#include "impctl/analysis1d/params.hpp"
#include "tolerances.hpp"

namespace impctl::test {

inline constexpr std::uint64_t kSeed = 20031590685ULL;  // the paper's DOI digits

/// Random but physically sensible 1-D parameters: masses 0.5..50 kg, damping and stiffness over
/// decades, gains and steps around the paper's.
inline analysis1d::Params random_params(std::mt19937_64& rng) {
  auto log_uniform = [&](double lo, double hi) {
    return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
  };
  analysis1d::Params p;
  p.plant = {log_uniform(0.5, 50.0), log_uniform(10.0, 5000.0), log_uniform(100.0, 1e5)};
  p.impedance = {log_uniform(0.5, 100.0), log_uniform(10.0, 5000.0), log_uniform(100.0, 1e5)};
  p.pb = {log_uniform(100.0, 1e4), log_uniform(10.0, 200.0)};
  p.im = {log_uniform(1.0, 1e3), log_uniform(1.0, 200.0)};
  p.im_step = log_uniform(1e-4, 2e-2);
  return p;
}

inline analysis1d::ModelErrors random_errors(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  return {u(rng), u(rng), u(rng)};
}

}  // namespace impctl::test
