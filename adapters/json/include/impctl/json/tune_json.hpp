#pragma once
// The JSON of the sampled-data analysis (the "sampled" block of impctl.analyze/1) and of impctl
// tune (impctl.tune/1), shared by the command line and the Python package.

#include <nlohmann/json.hpp>
#include <vector>

#include "impctl/analysis1d/sampled_loop.hpp"
#include "impctl/analysis1d/tuner.hpp"

namespace impctl::io {

nlohmann::json to_json(const std::array<analysis1d::SampledMethodReport, 3>& sampled, const analysis1d::SampledSettings& s);

nlohmann::json to_json(const analysis1d::UncertaintyBox& box);
nlohmann::json to_json(const analysis1d::Design& design);

/// impctl.tune/1: the settings, a design per method, and the Pareto front (may be empty).
nlohmann::json tune_json(const analysis1d::Params& p, const analysis1d::TuneSettings& s,
                         const std::vector<analysis1d::Design>& designs,
                         const std::vector<analysis1d::ParetoPoint>& front);

}  // namespace impctl::io
