#pragma once
// The JSON of the sampled-data analysis (the "sampled" block of impctl.analyze/1) and of impctl
// tune (impctl.tune/1) in its three forms (a 1-D config, a real arm's axes, a contact scenario),
// shared by the command line and the Python package.

#include <nlohmann/json.hpp>
#include <vector>

#include "impctl/analysis1d/sampled_loop.hpp"
#include "impctl/analysis1d/arm_tuning.hpp"
#include "impctl/analysis1d/contact_tuning.hpp"
#include "impctl/analysis1d/tuner.hpp"

namespace impctl::io {

nlohmann::json to_json(const std::array<analysis1d::SampledMethodReport, 3>& sampled, const analysis1d::SampledSettings& s);

nlohmann::json to_json(const analysis1d::UncertaintyBox& box);
nlohmann::json to_json(const analysis1d::Design& design);

/// impctl.tune/1: the settings, a design per method, and the Pareto front (may be empty).
nlohmann::json tune_json(const analysis1d::Params& p, const analysis1d::TuneSettings& s,
                         const std::vector<analysis1d::Design>& designs,
                         const std::vector<analysis1d::ParetoPoint>& front);

/// impctl.tune/1 of a real arm (tune --robot, --along): `arm` its file, `along` the scenario
/// whose nominal run gave the configurations ("" for a region); per axis the apparent mass's
/// range and its 1-D problem's tune_json.
nlohmann::json tune_arm_json(const std::string& arm, const std::string& along,
                             const std::vector<analysis1d::ArmAxisTuning>& axes);

/// impctl.tune/1 of a contact scenario (tune --scenario): the problem along the wall's normal,
/// its tune_json, the designs as the scenario's keys, and the validation when run.
nlohmann::json tune_scenario_json(const analysis1d::ContactTuning& tuning);

}  // namespace impctl::io
