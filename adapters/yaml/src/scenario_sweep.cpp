#include "impctl/yaml/scenario_sweep.hpp"

#include <cmath>
#include <cstdio>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>

#include "impctl/yaml/scenario_config.hpp"

namespace impctl::yaml {

namespace {

// the shortest text that reads back as the same double (format_number's)
std::string exact(double v) { return format_number(v); }

double axis_value(const SweepSpec& a, long i) {
  if (a.count == 1) return a.start;
  if (i == a.count - 1) return a.stop;  // the end exactly
  return a.start + (a.stop - a.start) * static_cast<double>(i) / static_cast<double>(a.count - 1);
}

// a CSV field: quoted when it holds a comma or a quote
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// the metrics' columns, in order
const char* const kMetricColumns =
    "status,diverged,diverged_at,rms_impedance_error,peak_impedance_error,rms_orientation_error,"
    "peak_orientation_error,contact_losses,time_out_of_contact,peak_force,steady_force,model_peak_force,"
    "model_steady_force,model_contact_losses,fault,fault_at,held_cycles,torque_limited_cycles,rate_limited_cycles,"
    "peak_torque,peak_torque_rate,near_singular_cycles,min_jacobian_sigma,mean_ik_iterations,max_ik_iterations,"
    "ik_failed_cycles,model_contact_time,time_out_of_model_contact,max_phase_contact_losses,first_contact_loss_at,min_force_after_impact";

std::string metric_fields(const RunMetrics& m) {
  std::string r = field(m.status) + "," + (m.diverged ? "1" : "0") + "," + exact(m.diverged_at);
  for (double v : {m.rms_impedance_error, m.peak_impedance_error, m.rms_orientation_error, m.peak_orientation_error}) {
    r += "," + exact(v);
  }
  r += "," + std::to_string(m.contact_losses) + "," + exact(m.time_out_of_contact);
  for (double v : {m.peak_force, m.steady_force, m.ideal_peak_force, m.ideal_steady_force}) r += "," + exact(v);
  r += "," + std::to_string(m.ideal_contact_losses) + "," + field(m.fault) + "," + exact(m.fault_at);
  r += "," + std::to_string(m.held_cycles) + "," + std::to_string(m.torque_limited_cycles) + "," +
       std::to_string(m.rate_limited_cycles) + "," + exact(m.peak_torque) + "," + exact(m.peak_torque_rate) + "," +
       std::to_string(m.near_singular_cycles) + "," + exact(m.min_jacobian_sigma) + "," +
       exact(m.mean_ik_iterations) + "," + std::to_string(m.max_ik_iterations) + "," +
       std::to_string(m.ik_failed_cycles) + "," + exact(m.ideal_contact_time) + "," + exact(m.time_out_of_ideal_contact) + "," +
       std::to_string(m.max_phase_contact_losses) + "," + exact(m.first_contact_loss_at) + "," +
       exact(m.min_force_after_impact);
  return r;
}

}  // namespace

std::vector<double> ScenarioSweep::values(long index) const {
  std::vector<double> v(spec_.points ? 0 : spec_.grid.size());
  for (std::size_t a = spec_.grid.size(); a-- > 0;) {
    const long count = spec_.grid[a].count;
    v[a] = axis_value(spec_.grid[a], index % count);
    index /= count;
  }
  return v;
}

std::string ScenarioSweep::point_fields(long index) const {
  std::string text;
  if (spec_.points) {
    const SweepPoint& p = spec_.points->points[static_cast<std::size_t>(index)];
    text += "," + field(p.label);
    for (const std::string& key : spec_.points->keys) text += "," + field(point_value(p, key));
    return text;
  }
  for (double v : values(index)) text += "," + exact(v);
  return text;
}

std::vector<Override> ScenarioSweep::overrides(long index) const {
  std::vector<Override> o = spec_.sets;
  if (spec_.points) {
    const SweepPoint& p = spec_.points->points[static_cast<std::size_t>(index)];
    o.insert(o.end(), p.values.begin(), p.values.end());
    return o;
  }
  const std::vector<double> v = values(index);
  for (std::size_t a = 0; a < v.size(); ++a) o.push_back({spec_.grid[a].key, exact(v[a])});
  return o;
}

std::unique_ptr<ScenarioSweep> ScenarioSweep::make(const ScenarioSweepSpec& spec, ParamErrors& errors) {
  const std::size_t before = errors.size();
  std::unique_ptr<ScenarioSweep> s(new ScenarioSweep());
  s->spec_ = spec;
  if (spec.points && !spec.grid.empty()) {
    errors.push_back({"--points", "'" + spec.points->path + "'", "cannot be given with --grid (a sweep is a grid or a list)"});
  }
  if (!spec.points && spec.grid.empty()) {
    errors.push_back({"--grid", "(none)", "required: one or more KEY=START:STOP:COUNT (or --points FILE)"});
  }
  if (spec.methods.empty()) errors.push_back({"--controller", "(none)", "must name one or more methods"});
  // each key one axis: a key twice would make two columns of which only the last is run
  for (std::size_t i = 0; i < spec.grid.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (spec.grid[j].key == spec.grid[i].key) {
        errors.push_back({"--grid", "'" + spec.grid[i].name + "'",
                          "sets " + spec.grid[i].key + ", which axis " + std::to_string(j + 1) +
                              " already sweeps: each key is one axis (give it once, with all its values)"});
        break;
      }
    }
  }
  s->source_ = ScenarioSource::from_file(spec.scenario_path);
  errors.insert(errors.end(), s->source_.read_errors().begin(), s->source_.read_errors().end());
  if (errors.size() > before) return nullptr;
  double points = 1.0;
  for (const SweepSpec& a : spec.grid) points *= a.count;
  if (spec.points) points = static_cast<double>(spec.points->points.size());
  const double runs = points * static_cast<double>(spec.methods.size());
  if (!(runs <= spec.max_runs)) {
    errors.push_back({spec.points ? "--points" : "--grid", format_number(points) + " points",
                      "make " + format_number(runs) + " runs, beyond the bound of " + format_number(spec.max_runs) +
                          (spec.points ? " (fewer points in the file)" : " (fewer points per axis)")});
    return nullptr;
  }
  s->points_ = static_cast<long>(points);
  if (spec.points) {
    // every point loads: an error names the point, its label and the scenario's message
    for (long i = 0; i < s->points_; ++i) {
      const SweepPoint& sp = spec.points->points[static_cast<std::size_t>(i)];
      const ScenarioLoadResult p = s->source_.load(s->overrides(i));
      for (const ParamError& e : p.errors) {
        errors.push_back({"--points", "'" + spec.points->path + "' point " + std::to_string(i + 1) +
                                          (sp.label.empty() ? "" : " (" + sp.label + ")"),
                          e.message()});
      }
      if (!p.errors.empty()) return nullptr;
      if (i == 0) s->steps_per_run_ = p.scenario.simulation.plant_steps();
    }
    return s;
  }
  // each axis' values, the others at their first: an error names the axis and its value
  for (std::size_t a = 0; a < spec.grid.size(); ++a) {
    for (long i = 0; i < spec.grid[a].count; ++i) {
      std::vector<Override> o = spec.sets;
      for (std::size_t b = 0; b < spec.grid.size(); ++b) {
        o.push_back({spec.grid[b].key, exact(axis_value(spec.grid[b], b == a ? i : 0))});
      }
      const ScenarioLoadResult p = s->source_.load(o);
      for (const ParamError& e : p.errors) {
        errors.push_back({"--grid", spec.grid[a].name + "=" + exact(axis_value(spec.grid[a], i)), e.message()});
      }
      if (!p.errors.empty()) return nullptr;
      if (a == 0 && i == 0) s->steps_per_run_ = p.scenario.simulation.plant_steps();
    }
  }
  return s;
}

std::string ScenarioSweep::signature() const {
  std::string sig = "# impctl sweep: scenario " + spec_.scenario_path;
  for (const Override& o : spec_.sets) sig += "; --set " + o.key + "=" + o.value;
  if (spec_.points) {
    char digest[32];
    std::snprintf(digest, sizeof(digest), "%016llx", static_cast<unsigned long long>(spec_.points->digest));
    sig += "; --points " + spec_.points->path + " (" + std::to_string(spec_.points->points.size()) +
           " points, FNV-1a " + digest + ")";
  }
  for (const SweepSpec& a : spec_.grid) {
    sig += "; --grid " + a.key + "=" + exact(a.start) + ":" + exact(a.stop) + ":" + std::to_string(a.count);
  }
  sig += "; --controller";
  for (Method m : spec_.methods) sig += " " + std::string(method_key(m));
  return sig + "; --plant " + spec_.plant + "\n";
}

std::string ScenarioSweep::header() const {
  std::string h = "point,method";
  if (spec_.points) {
    h += ",label";
    for (const std::string& key : spec_.points->keys) h += "," + field(key);
  }
  for (const SweepSpec& a : spec_.grid) h += "," + field(a.key);
  return h + "," + kMetricColumns + "\n";
}

std::vector<std::string> ScenarioSweep::point_rows(long index, const std::atomic<bool>* stop,
                                                   std::atomic<std::int64_t>* plant_steps_done) const {
  const std::string prefix_values = point_fields(index);
  std::vector<std::string> rows;
  const ScenarioLoadResult p = source_.load(overrides(index));
  std::unique_ptr<Plant> plant;
  std::string invalid;
  if (!p.errors.empty()) {
    invalid = "invalid: " + p.errors.front().message();
  } else if (spec_.plant_maker) {
    try {
      plant = spec_.plant_maker(p.scenario);
    } catch (const std::exception& e) {
      invalid = std::string("invalid: the plant: ") + e.what();
    }
  }
  RunOptions options;
  options.keep_samples = false;
  options.stop = stop;
  options.plant_steps_done = plant_steps_done;
  for (Method m : spec_.methods) {
    std::string row = std::to_string(index) + "," + std::string(method_key(m)) + prefix_values + ",";  // row_prefix
    if (!invalid.empty()) {
      RunMetrics none;
      none.status = invalid;
      row += metric_fields(none);
    } else {
      const SimulationResult r = run_robot_scenario(p.scenario, m, options, plant.get());
      if (r.stopped) return {};
      row += metric_fields(r.metrics);
    }
    rows.push_back(row + "\n");
  }
  return rows;
}

std::string ScenarioSweep::row_prefix(long index, Method m) const {
  return std::to_string(index) + "," + std::string(method_key(m)) + point_fields(index) + ",";
}

int sweep_threads(int jobs, long points) {
  const long asked = jobs > 0 ? jobs : static_cast<long>(std::max(1u, std::thread::hardware_concurrency()));
  return static_cast<int>(std::max<long>(1, std::min<long>(asked, points)));
}

long run_sweep(const ScenarioSweep& sweep, long first, long last, int jobs,
               const std::function<void(long, const std::vector<std::string>&)>& sink, const std::atomic<bool>* stop,
               SweepProgress* progress) {
  std::atomic<long> next{first};
  std::mutex lock;
  std::map<long, std::vector<std::string>> done;  // finished, waiting for those before them
  long written = first;
  const auto worker = [&] {
    for (;;) {
      if (stop != nullptr && stop->load()) return;
      const long i = next.fetch_add(1);
      if (i >= last) return;
      std::vector<std::string> rows =
          sweep.point_rows(i, stop, progress != nullptr ? &progress->plant_steps_done : nullptr);
      if (rows.empty()) return;  // stopped midway: the point is not kept
      const std::lock_guard<std::mutex> guard(lock);
      done.emplace(i, std::move(rows));
      while (!done.empty() && done.begin()->first == written) {
        sink(written, done.begin()->second);
        done.erase(done.begin());
        ++written;
      }
      if (progress != nullptr) progress->points_done.fetch_add(1);
    }
  };
  const int threads = sweep_threads(jobs, last - first);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return written;
}

}  // namespace impctl::yaml
