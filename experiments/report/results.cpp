#include "experiments/report/results.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <limits>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include <nlohmann/json.hpp>

namespace rli::report {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr std::string_view kCsvHeader = "replication,trial,steps,cost,cases,in_bounds";

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// One value as T. An integer must be an integral number within T's range:
// nlohmann converts 1e300 to int by a cast whose result is undefined.
template <typename T>
T convert(const json& value, const char* key, const std::string& where) {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    if (value.is_number()) {
      const double x = value.get<double>();
      const bool integral = value.is_number_integer() || (std::isfinite(x) && x == std::floor(x));
      const bool in_range = value.is_number_unsigned()
                                ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<T>::max())
                                : x >= static_cast<double>(std::numeric_limits<T>::min()) &&
                                      x <= static_cast<double>(std::numeric_limits<T>::max());
      if (!integral || !in_range)
        fail(where + ": key \"" + key + "\" is not an integer in range (" + value.dump() + ")");
      if (value.is_number_float()) return static_cast<T>(x);
    }
  }
  try {
    return value.get<T>();
  } catch (const json::exception&) {
    fail(where + ": key \"" + key + "\" has the wrong type (" + value.type_name() + ")");
  }
}

// Typed access to a required key, with the location in the error message.
template <typename T>
T required(const json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) fail(where + ": missing key \"" + key + "\"");
  return convert<T>(*it, key, where);
}

// Typed access to an optional key: absent or null gives nullopt.
template <typename T>
std::optional<T> optional_key(const json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::nullopt;
  return convert<T>(*it, key, where);
}

StatBlock read_stat_block(const json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_object()) fail(where + ": missing object \"" + key + "\"");
  const std::string inner = where + "." + key;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  // A null mean: no replication to average (every one diverged), or a
  // figure beyond double precision; the runner writes null, never NaN.
  if (it->find("mean") == it->end()) fail(inner + ": missing key \"mean\"");
  return StatBlock{.mean = optional_key<double>(*it, "mean", inner).value_or(kNaN),
                   .sd = optional_key<double>(*it, "sd", inner).value_or(kNaN),
                   .se = optional_key<double>(*it, "se", inner).value_or(kNaN),
                   .n = optional_key<std::size_t>(*it, "n", inner)};
}

template <typename T>
T parse_field(std::string_view text, const std::string& where, const char* column) {
  T value{};
  const auto* begin = text.data();
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end) {
    fail(where + ": bad " + column + " value \"" + std::string(text) + "\"");
  }
  return value;
}

ConfigurationResult read_configuration(const json& c, std::size_t index, const fs::path& dir,
                                       const std::string& file) {
  std::string where = file + ": configurations[" + std::to_string(index) + "]";
  if (!c.is_object()) fail(where + ": not an object");
  ConfigurationResult r;
  r.id = required<std::string>(c, "id", where);
  where += " (" + r.id + ")";
  r.environment = required<std::string>(c, "environment", where);
  r.approximator = required<std::string>(c, "approximator", where);
  r.skewing = optional_key<std::string>(c, "skewing", where);
  r.replications = required<int>(c, "replications", where);
  r.trials = required<int>(c, "trials", where);
  r.report_trial = required<int>(c, "report_trial", where);
  r.max_steps = required<int>(c, "max_steps", where);
  r.cost = read_stat_block(c, "cost", where);
  r.steps = read_stat_block(c, "steps", where);
  r.first_all_in_bounds_trial = optional_key<int>(c, "first_all_in_bounds_trial", where);
  r.wall_seconds = required<double>(c, "wall_seconds", where);
  r.diverged_replications = optional_key<int>(c, "diverged_replications", where);
  r.trials_csv = dir / required<std::string>(c, "trials_csv", where);
  if (!fs::is_regular_file(r.trials_csv)) {
    fail("missing per-trial CSV " + r.trials_csv.string() + " (configuration " + r.id + ")");
  }
  r.rows = read_trials_csv(r.trials_csv);
  r.cost_ratio_to_optimal = optional_key<double>(c, "cost_ratio_to_optimal", where);
  if (const auto t = optional_key<std::string>(c, "trajectory_csv", where)) {
    r.trajectory_csv = dir / *t;
    if (!fs::is_regular_file(*r.trajectory_csv))
      fail("missing trajectory CSV " + r.trajectory_csv->string() + " (configuration " + r.id + ")");
  }
  if (const auto o = c.find("optimal"); o != c.end() && o->is_object()) {
    r.dp_value = optional_key<double>(*o, "dp_value", where + ".optimal");
    r.optimal_grid = optional_key<std::string>(*o, "grid", where + ".optimal");
  }
  return r;
}

}  // namespace

std::size_t ConfigurationResult::cost_sample_size() const {
  return cost.n.value_or(static_cast<std::size_t>(std::max(replications, 0)));
}

const ConfigurationResult* RunResults::find(const std::string& id) const {
  for (const ConfigurationResult& c : configurations) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

std::vector<TrialRow> read_trials_csv(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) fail("cannot open per-trial CSV " + csv.string());
  std::vector<TrialRow> rows;
  std::string line;
  int line_number = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string_view text = trim(line);
    if (text.empty()) continue;
    if (!header_seen) {
      if (text.front() == '#') continue;  // leading comment lines
      if (text != kCsvHeader) {
        fail(csv.string() + ":" + std::to_string(line_number) + ": expected header \"" +
             std::string(kCsvHeader) + "\", got \"" + std::string(text) + "\"");
      }
      header_seen = true;
      continue;
    }
    const std::string where = csv.string() + ":" + std::to_string(line_number);
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
      const auto comma = text.find(',', start);
      fields.push_back(trim(text.substr(start, comma - start)));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (fields.size() != 6) {
      fail(where + ": expected 6 fields, got " + std::to_string(fields.size()));
    }
    TrialRow row;
    row.replication = parse_field<int>(fields[0], where, "replication");
    row.trial = parse_field<int>(fields[1], where, "trial");
    row.steps = parse_field<int>(fields[2], where, "steps");
    row.cost = parse_field<double>(fields[3], where, "cost");
    row.cases = parse_field<int>(fields[4], where, "cases");
    const int in_bounds = parse_field<int>(fields[5], where, "in_bounds");
    if (in_bounds != 0 && in_bounds != 1) fail(where + ": in_bounds must be 0 or 1");
    row.in_bounds = in_bounds == 1;
    if (row.replication < 0 || row.trial < 1) {
      fail(where + ": replication must be >= 0 and trial >= 1");
    }
    rows.push_back(row);
  }
  if (!header_seen) fail(csv.string() + ": no header line \"" + std::string(kCsvHeader) + "\"");
  return rows;
}

RunResults load_results(const fs::path& results_dir) {
  if (!fs::is_directory(results_dir)) fail("results folder not found: " + results_dir.string());
  const fs::path summary_path = results_dir / "summary.json";
  if (fs::exists(summary_path) && !fs::is_regular_file(summary_path))  // a FIFO would block
    fail(summary_path.string() + " is not a regular file");
  std::ifstream in(summary_path);
  if (!in) fail("cannot open " + summary_path.string());
  const std::string file = summary_path.string();
  json summary;
  try {
    summary = json::parse(in);
  } catch (const json::parse_error& e) {
    fail("malformed JSON in " + file + ": " + e.what());
  }
  if (!summary.is_object()) fail(file + ": top level is not an object");

  RunResults run;
  run.directory = results_dir;
  run.replications = required<int>(summary, "replications", file);
  const auto seed = summary.find("seed");
  if (seed == summary.end()) fail(file + ": missing key \"seed\"");
  run.seed = seed->is_string() ? seed->get<std::string>() : seed->dump();
  run.wall_seconds = required<double>(summary, "wall_seconds", file);
  run.commit = optional_key<std::string>(summary, "commit", file);
  run.date = optional_key<std::string>(summary, "date", file);
  run.machine = optional_key<std::string>(summary, "machine", file);
  const auto configurations = summary.find("configurations");
  if (configurations == summary.end() || !configurations->is_array()) {
    fail(file + ": missing array \"configurations\"");
  }
  for (std::size_t i = 0; i < configurations->size(); ++i) {
    run.configurations.push_back(read_configuration((*configurations)[i], i, results_dir, file));
  }
  return run;
}

}  // namespace rli::report
