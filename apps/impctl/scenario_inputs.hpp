#pragma once
// A scenario file as the inputs an output must not overwrite: the file, and each file its
// `base:` chain reads (yaml::ScenarioSource::base_files).

#include <string>

#include "impctl/yaml/scenario_config.hpp"
#include "output_file.hpp"

namespace impctl::app {

/// {key, path} and {"base", file} for each file of the base chain (none when path is empty)
inline NamedPaths scenario_inputs(const std::string& key, const std::string& path) {
  NamedPaths inputs = {{key, path}};
  if (path.empty()) return inputs;
  const yaml::ScenarioSource source = yaml::ScenarioSource::from_file(path);  // alive while its files are read
  for (const std::string& file : source.base_files()) inputs.push_back({"base", file});
  return inputs;
}

}  // namespace impctl::app
