#pragma once
// The results of a sweep as they arrive: one line per finished job
// (configuration, replication) in DIR/jobs.journal, appended and flushed as
// each job finishes, so a killed run loses no finished work, and
// --resume reruns only the jobs that have no line. The same line is the
// message a worker process sends the coordinator.
//
// A line: "job K R HASH STATUS CASES_REFUSED SECONDS N TRIAL... MESSAGE CRC",
// HASH the configuration's (checkpoint.h: every option that decides the
// numbers), each trial "steps:cost:cases:in_bounds" with the cost a
// hexadecimal float (exact round trip), MESSAGE hex-encoded text ('-' for
// none), CRC the CRC-32 of everything before it. A line torn by a kill
// fails its checksum and is ignored.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/lib/runner.h"
#include "experiments/lib/sweep_grid.h"

namespace rli::sweep {

struct JobRecord {
  Job job;
  std::string hash;  // configuration_hash() of the job's configuration
  ReplicationResult result;
  double seconds = 0.0;  // the job's wall time (not part of the results)
};

// One line, without the newline.
std::string encode(const JobRecord& record);
// The record of a line; nullopt for a damaged or malformed one.
std::optional<JobRecord> decode(const std::string& line);

inline constexpr const char* journal_header = "# rli-sweep-journal 1";
std::filesystem::path journal_path(const std::filesystem::path& results);

// Appends lines to the journal: each is flushed at once (a killed process
// loses none), and synced to the disk at least once a second and at the end.
class Journal {
 public:
  explicit Journal(const std::filesystem::path& path);  // creates it with its header if missing
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;
  void append(const std::string& line);  // throws std::runtime_error naming the file

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::chrono::steady_clock::time_point synced_{};
};

struct JournalContents {
  std::vector<JobRecord> records;  // in file order
  int damaged = 0;                 // lines that failed their checksum or did not parse
};

// Every record of the journal at path (empty if there is none); throws
// std::runtime_error if it exists but is not a journal.
JournalContents read_journal(const std::filesystem::path& path);

}  // namespace rli::sweep
