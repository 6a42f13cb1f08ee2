#pragma once
// Finished replications kept on disk while a run is in progress, so an
// interrupted run can be resumed (--resume) and still give the same final
// trials.csv / summary.json as an uninterrupted one.
//
// <output>/replications/r<k>.csv holds replication k: a header with a format
// version, the configuration id, a hash of every option that can change the
// replication's numbers and those options themselves, then one line per trial
// with the cost as a hexadecimal float (exact round trip), with --save-agent
// the learned agent, and a CRC-32 of all the lines before it. Each file is
// written under a temporary name and renamed into place, so a file that exists
// is complete; the checksum catches changes made after.

#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/lib/config.h"
#include "experiments/lib/runner.h"

namespace rli {

// A checkpoint that cannot be used: another configuration (a usage error:
// the command differs from the interrupted one) or a damaged file.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int checkpoint_format_version = 2;

// The options that decide a replication's numbers: every effective option
// except threads, output, config, replications, report_trial and save-agent
// (replication r depends only on (seed, r) and the rest of the
// configuration); load-agent by the loaded file's content.
std::map<std::string, std::string> replication_options(const ExperimentConfig& c);

// 64-bit FNV-1a hash of replication_options(c), as 16 hexadecimal digits.
std::string configuration_hash(const ExperimentConfig& c);

std::filesystem::path checkpoint_folder(const std::filesystem::path& output);
std::filesystem::path checkpoint_file(const std::filesystem::path& output, int replication);

// Writes replication r atomically (temporary name, then rename).
void save_replication(const std::filesystem::path& output, const ExperimentConfig& c, int replication,
                      const ReplicationResult& result);

// Reads one checkpoint file written for c; throws CheckpointError naming the
// file when it belongs to another configuration (first differing option) or
// is damaged.
ReplicationResult load_replication(const std::filesystem::path& file, const ExperimentConfig& c, int replication);

struct Checkpoints {
  std::vector<bool> present;                  // one per replication of c
  std::vector<ReplicationResult> results;     // valid where present
  int count = 0;
};

// Every checkpoint of replications 0 .. c.replications-1 found under output.
Checkpoints load_checkpoints(const std::filesystem::path& output, const ExperimentConfig& c);

// Removes the checkpoint files (r<k>.csv and stale temporaries) and the
// folder when it is left empty. Other files are left alone.
void remove_checkpoints(const std::filesystem::path& output);

}  // namespace rli
