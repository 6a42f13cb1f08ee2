#include "experiments/lib/checkpoint.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include "experiments/lib/output_file.h"

namespace rli {

namespace {

const char* const magic = "# rli-replication";

std::string one_line(std::string s) {
  for (char& ch : s)
    if (ch == '\n' || ch == '\r') ch = ' ';
  return s;
}

std::string hex_double(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", x);
  return buffer;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// "r<digits>.csv" -> digits, else -1.
long replication_of(const std::string& name) {
  if (name.size() < 6 || name[0] != 'r' || name.substr(name.size() - 4) != ".csv") return -1;
  const std::string digits = name.substr(1, name.size() - 5);
  if (digits.empty() || digits.size() > 9) return -1;
  for (char ch : digits)
    if (ch < '0' || ch > '9') return -1;
  return std::stol(digits);
}

}  // namespace

std::map<std::string, std::string> replication_options(const ExperimentConfig& c) {
  std::map<std::string, std::string> o;
  for (const auto& [key, value] : c.effective)
    if (key != "threads" && key != "output" && key != "config" && key != "replications" && key != "report_trial" &&
        key != "help")
      o[key] = one_line(value);
  return o;
}

std::string configuration_hash(const ExperimentConfig& c) {
  std::uint64_t h = 14695981039346656037ull;
  auto add = [&h](const std::string& s) {
    for (unsigned char ch : s) {
      h ^= ch;
      h *= 1099511628211ull;
    }
  };
  add(c.id() + "\n");
  for (const auto& [key, value] : replication_options(c)) add(key + " = " + value + "\n");
  char buffer[20];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

std::filesystem::path checkpoint_folder(const std::filesystem::path& output) { return output / "replications"; }

std::filesystem::path checkpoint_file(const std::filesystem::path& output, int replication) {
  std::string name(1, 'r');
  name += std::to_string(replication);
  name += ".csv";
  return checkpoint_folder(output) / name;
}

void save_replication(const std::filesystem::path& output, const ExperimentConfig& c, int replication,
                      const ReplicationResult& result) {
  OutputFile file(checkpoint_file(output, replication));
  auto& out = file.stream();
  out << magic << ' ' << checkpoint_format_version << '\n';
  out << "# configuration " << c.id() << '\n';
  out << "# hash " << configuration_hash(c) << '\n';
  out << "# replication " << replication << '\n';
  out << "# status " << (result.diverged ? "diverged" : "finished") << '\n';
  out << "# message " << one_line(result.message) << '\n';
  out << "# cases_refused " << result.cases_refused << '\n';
  for (const auto& [key, value] : replication_options(c)) out << "# option " << key << " = " << value << '\n';
  out << "trial,steps,cost,cases,in_bounds\n";
  for (std::size_t t = 0; t < result.trials.size(); ++t) {
    const auto& tr = result.trials[t];
    out << t + 1 << ',' << tr.steps << ',' << hex_double(tr.cost) << ',' << tr.cases << ',' << (tr.in_bounds ? 1 : 0)
        << '\n';
  }
  out << "# end " << result.trials.size() << '\n';
  file.commit();
}

ReplicationResult load_replication(const std::filesystem::path& file, const ExperimentConfig& c, int replication) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))  // a FIFO would block
    throw CheckpointError("'" + name + "' is not a regular file; delete it to rerun replication " +
                          std::to_string(replication));
  std::ifstream in(file);
  if (!in) throw CheckpointError("cannot read '" + name + "'");
  auto damaged = [&](int line, const std::string& why) {
    return CheckpointError("'" + name + "' is damaged (line " + std::to_string(line) + ": " + why +
                           "); delete it to rerun replication " + std::to_string(replication));
  };
  std::string line;
  int n = 0;
  auto next = [&]() -> bool {
    if (!std::getline(in, line)) return false;
    ++n;
    return true;
  };
  if (!next() || !starts_with(line, magic)) throw damaged(1, "not a replication file");
  if (line != std::string(magic) + " " + std::to_string(checkpoint_format_version))
    throw CheckpointError("'" + name + "' has format '" + line.substr(2) + "'; this program reads version " +
                          std::to_string(checkpoint_format_version) + "; rerun without --resume");

  ReplicationResult result;
  std::string configuration, hash, status;
  long stored_replication = -1;
  std::map<std::string, std::string> options;
  bool header_done = false;
  while (!header_done) {
    if (!next()) throw damaged(n, "the header ends early");
    if (starts_with(line, "# configuration ")) configuration = line.substr(16);
    else if (starts_with(line, "# hash ")) hash = line.substr(7);
    else if (starts_with(line, "# replication ")) stored_replication = std::atol(line.c_str() + 14);
    else if (starts_with(line, "# status ")) status = line.substr(9);
    else if (starts_with(line, "# message ")) result.message = line.substr(10);
    else if (starts_with(line, "# cases_refused ")) result.cases_refused = std::strtoull(line.c_str() + 16, nullptr, 10);
    else if (line == "# message") result.message.clear();
    else if (starts_with(line, "# option ")) {
      const auto eq = line.find(" = ", 9);
      if (eq == std::string::npos) throw damaged(n, "bad option line");
      options[line.substr(9, eq - 9)] = line.substr(eq + 3);
    } else if (line == "trial,steps,cost,cases,in_bounds") header_done = true;
    else throw damaged(n, "unexpected line");
  }
  if (stored_replication != replication) throw damaged(1, "it holds replication " + std::to_string(stored_replication));

  // Another configuration: name the first option that differs.
  const auto here = replication_options(c);
  if (configuration != c.id() || hash != configuration_hash(c) || options != here) {
    std::string what;
    if (configuration != c.id()) {
      what = "configuration " + configuration + " there, " + c.id() + " here";
    } else {
      for (const auto& [key, value] : here) {
        const auto it = options.find(key);
        if (it == options.end()) { what = key + " missing there"; break; }
        if (it->second != value) { what = key + " = " + it->second + " there, " + value + " here"; break; }
      }
      if (what.empty())
        for (const auto& [key, value] : options)
          if (!here.count(key)) { what = key + " = " + value + " there, not set here"; break; }
      if (what.empty()) what = "hash " + hash + " there, " + configuration_hash(c) + " here";
    }
    throw CheckpointError("--resume: '" + name + "' was written by another configuration (" + what +
                          "); resume with the options of the interrupted run, or run without --resume to start over");
  }
  if (status != "finished" && status != "diverged") throw damaged(n, "unknown status '" + status + "'");
  result.finished = true;
  result.diverged = status == "diverged";

  bool ended = false;
  while (next()) {
    if (starts_with(line, "# end ")) {
      const long count = std::atol(line.c_str() + 6);
      if (count != static_cast<long>(result.trials.size())) throw damaged(n, "trial count does not match");
      ended = true;
      break;
    }
    std::stringstream fields(line);
    std::string f[5];
    int k = 0;
    while (k < 5 && std::getline(fields, f[k], ',')) ++k;
    std::string rest;
    if (k != 5 || std::getline(fields, rest)) throw damaged(n, "expected 5 fields");
    char* end = nullptr;
    errno = 0;
    const long trial = std::strtol(f[0].c_str(), &end, 10);
    if (*end != '\0' || trial != static_cast<long>(result.trials.size()) + 1) throw damaged(n, "bad trial number");
    TrialRecord r;
    const long steps = std::strtol(f[1].c_str(), &end, 10);
    if (*end != '\0' || f[1].empty() || steps < 0 || steps > 1000000000L) throw damaged(n, "bad steps");
    r.steps = static_cast<int>(steps);
    r.cost = std::strtod(f[2].c_str(), &end);
    if (*end != '\0' || f[2].empty()) throw damaged(n, "bad cost");
    const unsigned long long cases = std::strtoull(f[3].c_str(), &end, 10);
    if (*end != '\0' || f[3].empty() || errno == ERANGE) throw damaged(n, "bad cases");
    r.cases = static_cast<std::size_t>(cases);
    if (f[4] != "0" && f[4] != "1") throw damaged(n, "bad in_bounds");
    r.in_bounds = f[4] == "1";
    result.trials.push_back(r);
  }
  if (!ended) throw damaged(n, "truncated");
  if (!result.diverged && static_cast<int>(result.trials.size()) != c.trials)
    throw damaged(n, "it holds " + std::to_string(result.trials.size()) + " trials, the run has " +
                         std::to_string(c.trials));
  return result;
}

Checkpoints load_checkpoints(const std::filesystem::path& output, const ExperimentConfig& c) {
  Checkpoints cp;
  const auto n = static_cast<std::size_t>(c.replications);
  cp.present.assign(n, false);
  cp.results.resize(n);
  const auto folder = checkpoint_folder(output);
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return cp;
  for (std::size_t r = 0; r < n; ++r) {
    const auto file = checkpoint_file(output, static_cast<int>(r));
    if (!std::filesystem::exists(file, ec)) continue;
    cp.results[r] = load_replication(file, c, static_cast<int>(r));
    cp.present[r] = true;
    ++cp.count;
  }
  return cp;
}

void remove_checkpoints(const std::filesystem::path& output) {
  const auto folder = checkpoint_folder(output);
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return;
  std::vector<std::filesystem::path> doomed;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    const auto tmp = name.find(".csv.tmp.");
    if (replication_of(name) >= 0 || (tmp != std::string::npos && replication_of(name.substr(0, tmp + 4)) >= 0))
      doomed.push_back(entry.path());
  }
  for (const auto& p : doomed) std::filesystem::remove(p, ec);
  if (std::filesystem::is_empty(folder, ec) && !ec) std::filesystem::remove(folder, ec);
}

}  // namespace rli
