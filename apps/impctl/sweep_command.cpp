// impctl sweep: a contact scenario over a grid of its keys, on a thread pool, into a CSV that a
// rerun of the same command resumes.

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "impctl/yaml/scenario_sweep.hpp"
#include "output.hpp"
#include "output_file.hpp"
#include "scenario_inputs.hpp"
#include "plants.hpp"
#include "run_control.hpp"

namespace impctl::app {

namespace {

// The rows already in `path` from an earlier run of the same sweep: their count of whole points,
// and the file cut after them (a row cut short by a kill is dropped). nullopt with an error when
// the file holds something else.
std::optional<long> resume_point(const std::string& path, const yaml::ScenarioSweep& sweep, ParamErrors& errors) {
  // a sweep resumes from its file, so the file is a regular one: a device (/dev/full reads
  // zeros for ever) or a pipe has nothing to resume from and cannot be cut
  struct stat st{};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    errors.push_back({"--csv", "'" + path + "'",
                      "must be a regular file (a sweep resumes from its own file), not a device, a pipe or a folder"});
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return 0;  // a new file
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.empty()) return 0;
  const std::string head = sweep.signature() + sweep.header();
  if (text.compare(0, head.size(), head) != 0) {
    errors.push_back({"--csv", "'" + path + "'",
                      "holds another sweep or another file (its first lines are not this sweep's signature and "
                      "header); remove it or choose another file"});
    return std::nullopt;
  }
  const long methods = static_cast<long>(sweep.spec().methods.size());
  const auto columns = [](const std::string& line) {  // fields of a CSV line ("" quotes a comma)
    long n = 1;
    bool quoted = false;
    for (const char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) ++n;
    }
    return n;
  };
  const long header_columns = columns(sweep.header().substr(0, sweep.header().size() - 1));
  long rows = 0, whole_rows = 0, line_number = static_cast<long>(std::count(head.begin(), head.end(), '\n'));
  std::size_t end = head.size(), kept_end = head.size();
  for (;;) {
    const std::size_t nl = text.find('\n', end);
    if (nl == std::string::npos) break;  // a row cut short by a kill: dropped, and computed again
    const std::string row = text.substr(end, nl - end);
    ++line_number;
    const long point = rows / methods;
    // a whole row claims a point: it must be that point of this sweep, with its swept values
    // as this sweep gives them, and every column; else it was edited or comes from elsewhere
    if (point >= sweep.points()) {
      errors.push_back({"--csv", "'" + path + "' line " + std::to_string(line_number),
                        "is a row beyond the sweep's " + std::to_string(sweep.points()) +
                            " points; remove the file or choose another"});
      return std::nullopt;
    }
    const std::string expected = sweep.row_prefix(point, sweep.spec().methods[static_cast<std::size_t>(rows % methods)]);
    if (row.compare(0, expected.size(), expected) != 0 || columns(row) != header_columns) {
      errors.push_back({"--csv", "'" + path + "' line " + std::to_string(line_number),
                        "must be row " + std::to_string(rows + 1) + " of this sweep, starting '" + expected + "' with " +
                            std::to_string(header_columns) + " columns; it starts '" + row.substr(0, expected.size()) +
                            "' with " + std::to_string(columns(row)) +
                            " (edited by hand, or another sweep's): remove the file or choose another"});
      return std::nullopt;
    }
    ++rows;
    end = nl + 1;
    if (rows % methods == 0) {
      kept_end = end;
      whole_rows = rows;
    }
  }
  if (kept_end != text.size()) {  // cut after the last whole point
    if (truncate(path.c_str(), static_cast<off_t>(kept_end)) != 0) {
      errors.push_back({"--csv", "'" + path + "'", "cannot be cut after its last whole point to resume"});
      return std::nullopt;
    }
  }
  return whole_rows / methods;

}

}  // namespace

namespace {
// the options as the sweep's spec; errors named by option
yaml::ScenarioSweepSpec sweep_spec(const SweepOptions& o, ParamErrors& errors) {
  yaml::ScenarioSweepSpec spec;
  spec.scenario_path = o.scenario_path;
  if (o.scenario_path.empty()) errors.push_back({"scenario", "(missing)", "required: a scenario YAML file"});
  for (const auto& text : o.sets) {
    if (auto parsed = yaml::parse_override(text, "--set", errors)) spec.sets.push_back(*parsed);
  }
  for (const auto& text : o.grid) {
    if (auto parsed = yaml::parse_sweep(text, errors, "--grid")) spec.grid.push_back(*parsed);
  }
  if (!o.points_path.empty()) spec.points = yaml::load_sweep_points(o.points_path, errors);
  if (o.controller == "all") {
    spec.methods.assign(kAllMethods.begin(), kAllMethods.end());
  } else if (auto m = method_from_key(o.controller)) {
    spec.methods.push_back(*m);
  } else {
    errors.push_back({"--controller", "'" + o.controller + "'", "must be one of db, pb, im, all"});
  }
  if (o.csv_path.empty()) errors.push_back({"--csv", "(missing)", "required: the file the rows go to (and resume from)"});
  if (o.jobs < 0 || o.jobs > 1024) {
    errors.push_back({"--jobs", std::to_string(o.jobs), "must be 0 (all cores) to 1024"});
  }
  spec.plant = o.plant;
  if (!plant_engine_known(o.plant)) errors.push_back({"--plant", "'" + o.plant + "'", "must be builtin or mujoco"});
  spec.plant_maker = plant_maker(o.plant);
  NamedPaths inputs = scenario_inputs("scenario", o.scenario_path);
  inputs.push_back({"--points", o.points_path});
  refuse_outputs_over_inputs({{"--csv", o.csv_path}}, inputs, errors);
  return spec;
}
}  // namespace

int run_sweep_command(const SweepOptions& o) {
  ParamErrors errors;
  const yaml::ScenarioSweepSpec spec = sweep_spec(o, errors);
  if (!errors.empty()) return report_errors(errors);
  const std::unique_ptr<yaml::ScenarioSweep> sweep = yaml::ScenarioSweep::make(spec, errors);
  if (!sweep) return report_errors(errors);

  const std::optional<long> first = resume_point(o.csv_path, *sweep, errors);
  if (!first) return report_errors(errors);
  // written in place, point by point, and flushed after each: the file is what a rerun resumes
  // from (its last point cut short is dropped then), so there is no temporary file
  std::FILE* out = std::fopen(o.csv_path.c_str(), *first == 0 ? "wb" : "ab");
  if (out == nullptr) {
    return report_write_failure("--csv", o.csv_path, std::string("cannot be opened for writing: ") + std::strerror(errno));
  }
  std::string write_error;
  const auto put = [&](const std::string& text) {
    if (write_error.empty() && std::fwrite(text.data(), 1, text.size(), out) != text.size()) {
      write_error = std::strerror(errno);
    }
  };
  if (*first == 0) put(sweep->signature() + sweep->header());
  const int jobs = yaml::sweep_threads(o.jobs, sweep->points() - *first);
  if (const unsigned cores = std::thread::hardware_concurrency(); cores > 0 && jobs > static_cast<int>(cores)) {
    std::cerr << "impctl: warning: --jobs " << o.jobs << ": the sweep runs " << jobs << " threads (at most one per "
              << "point) on " << cores << " cores, which they share\n";
  }

  std::atomic<bool>& stop = stop_requested();
  yaml::SweepProgress progress;
  const auto start = std::chrono::steady_clock::now();
  long next = *first;
  {
    const double steps = sweep->plant_steps_per_run() * static_cast<double>(sweep->runs() - *first * static_cast<long>(spec.methods.size()));
    ProgressBar bar("sweep", steps, [&] { return static_cast<double>(progress.plant_steps_done.load()); });
    next = yaml::run_sweep(
        *sweep, *first, sweep->points(), jobs,
        [&](long, const std::vector<std::string>& rows) {
          for (const auto& r : rows) put(r);
          if (write_error.empty() && std::fflush(out) != 0) write_error = std::strerror(errno);
        },
        &stop, &progress);
  }
  if (std::fclose(out) != 0 && write_error.empty()) write_error = std::strerror(errno);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!write_error.empty()) {
    return report_write_failure("--csv", o.csv_path,
                                "could not be written completely: " + write_error +
                                    " (the whole points before the failure stay in it; the same command resumes)");
  }
  const long methods = static_cast<long>(spec.methods.size());
  if (next < sweep->points()) {
    std::cerr << "impctl: interrupted: " << next << " of " << sweep->points() << " points (" << next * methods
              << " rows) are in " << o.csv_path << "; the same command resumes from point " << next << "\n";
    return interrupted_status();
  }
  char line[256];
  std::snprintf(line, sizeof(line), "impctl sweep: %ld points x %ld methods = %ld runs", sweep->points(), methods,
                sweep->runs());
  std::cout << line;
  if (*first > 0) std::cout << " (" << *first << " points resumed from the file)";
  std::snprintf(line, sizeof(line), "; %.1f s on %d threads (plant %s); rows in ", seconds, jobs, o.plant.c_str());
  std::cout << line << o.csv_path << "\n";
  return kExitOk;
}

}  // namespace impctl::app
