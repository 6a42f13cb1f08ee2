#include "experiments/lib/sweep_journal.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "experiments/lib/output_file.h"

namespace rli::sweep {

namespace {

std::string hex_double(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", x);
  return buffer;
}

std::string hex_text(const std::string& s) {
  if (s.empty()) return "-";
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char ch : s) {
    out += digits[ch >> 4];
    out += digits[ch & 15];
  }
  return out;
}

bool unhex_text(const std::string& s, std::string& out) {
  out.clear();
  if (s == "-") return true;
  if (s.size() % 2 != 0) return false;
  auto nibble = [](char ch) {
    if (ch >= '0' && ch <= '9') return ch - '0';
    if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
    return -1;
  };
  for (std::size_t i = 0; i < s.size(); i += 2) {
    const int hi = nibble(s[i]), lo = nibble(s[i + 1]);
    if (hi < 0 || lo < 0) return false;
    out += static_cast<char>(hi * 16 + lo);
  }
  return true;
}

bool to_long(const std::string& s, long long& v) {
  if (s.empty() || s.size() > 18) return false;
  for (char ch : s)
    if (ch < '0' || ch > '9') return false;
  v = std::stoll(s);
  return true;
}

bool to_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

std::string encode(const JobRecord& record) {
  const auto& r = record.result;
  std::ostringstream out;
  out << "job " << record.job.configuration << ' ' << record.job.replication << ' ' << record.hash << ' '
      << (r.diverged ? "diverged" : "finished") << ' ' << r.cases_refused << ' ' << hex_double(record.seconds) << ' '
      << r.trials.size();
  for (const auto& t : r.trials)
    out << ' ' << t.steps << ':' << hex_double(t.cost) << ':' << t.cases << ':' << (t.in_bounds ? 1 : 0);
  out << ' ' << hex_text(r.message);
  const std::string body = out.str();
  return body + ' ' + crc32_hex(crc32(body));
}

std::optional<JobRecord> decode(const std::string& line) {
  const auto last = line.rfind(' ');
  if (last == std::string::npos || line.size() - last - 1 != 8) return std::nullopt;
  const std::string body = line.substr(0, last);
  if (crc32_hex(crc32(body)) != line.substr(last + 1)) return std::nullopt;
  std::istringstream in(body);
  std::string word, status, hash;
  std::vector<std::string> w;
  while (in >> word) w.push_back(word);
  if (w.size() < 9 || w[0] != "job") return std::nullopt;
  JobRecord rec;
  long long k = 0, r = 0, refused = 0, n = 0;
  if (!to_long(w[1], k) || !to_long(w[2], r) || !to_long(w[5], refused) || !to_long(w[7], n)) return std::nullopt;
  if (k > 1000000000 || r > 1000000000 || static_cast<long long>(w.size()) != 9 + n) return std::nullopt;
  rec.job = {static_cast<int>(k), static_cast<int>(r)};
  rec.hash = w[3];
  if (w[4] != "finished" && w[4] != "diverged") return std::nullopt;
  rec.result.finished = true;
  rec.result.diverged = w[4] == "diverged";
  rec.result.cases_refused = static_cast<std::size_t>(refused);
  if (!to_double(w[6], rec.seconds)) return std::nullopt;
  rec.result.trials.reserve(static_cast<std::size_t>(n));
  for (long long t = 0; t < n; ++t) {
    const std::string& item = w[static_cast<std::size_t>(8 + t)];
    std::vector<std::string> f;
    std::size_t start = 0;
    for (;;) {
      const auto colon = item.find(':', start);
      f.push_back(item.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
    long long steps = 0, cases = 0;
    TrialRecord tr;
    if (f.size() != 4 || !to_long(f[0], steps) || !to_double(f[1], tr.cost) || !to_long(f[2], cases) ||
        (f[3] != "0" && f[3] != "1"))
      return std::nullopt;
    tr.steps = static_cast<int>(steps);
    tr.cases = static_cast<std::size_t>(cases);
    tr.in_bounds = f[3] == "1";
    rec.result.trials.push_back(tr);
  }
  if (!unhex_text(w.back(), rec.result.message)) return std::nullopt;
  return rec;
}

std::filesystem::path journal_path(const std::filesystem::path& results) { return results / "jobs.journal"; }

Journal::Journal(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  const bool fresh = !std::filesystem::exists(path, ec) || std::filesystem::file_size(path, ec) == 0;
  file_ = std::fopen(path.c_str(), "ab");
  if (file_ == nullptr) throw std::runtime_error("cannot open " + path.string() + " for appending");
  if (fresh) {
    append(journal_header);
    return;
  }
  // A line torn by a kill must not swallow the next one.
  std::ifstream tail(path, std::ios::binary);
  tail.seekg(-1, std::ios::end);
  char last = '\n';
  if (tail.get(last) && last != '\n') append("");
}

Journal::~Journal() {
  if (file_ != nullptr) {
    ::fsync(fileno(file_));
    std::fclose(file_);
  }
}

void Journal::append(const std::string& line) {
  const std::string text = line + '\n';
  // Flushed per line: once the kernel has it, a killed process loses no
  // finished job. Synced to the disk at most once a second: a sync can cost
  // milliseconds (more on a network file system), a short job not much more.
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0)
    throw std::runtime_error("cannot write " + path_.string());
  const auto now = std::chrono::steady_clock::now();
  if (now - synced_ >= std::chrono::seconds(1)) {
    if (::fsync(fileno(file_)) != 0) throw std::runtime_error("cannot write " + path_.string());
    synced_ = now;
  }
}

JournalContents read_journal(const std::filesystem::path& path) {
  JournalContents contents;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return contents;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error(path.string() + " is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (first) {
      if (line != journal_header) throw std::runtime_error(path.string() + " is not a sweep journal");
      first = false;
      continue;
    }
    if (line.empty()) continue;
    if (auto rec = decode(line)) contents.records.push_back(std::move(*rec));
    else ++contents.damaged;
  }
  return contents;
}

}  // namespace rli::sweep
