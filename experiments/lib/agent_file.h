#pragma once
// Saved agents (--save-agent / --load-agent): the learned approximator of
// every replication of a run, with the configuration it was learned under
// and a format version. Text, with doubles in hexadecimal floating point so
// a reload is exact:
//
//   rli-agent-file 2
//   configuration double_integrator/cmac/uniform
//   key skewing = uniform            (one line per structural option)
//   replications 36
//   replication 0
//   cmac 28548 ... (the approximator's block, agents/learned_state.h)
//   end-replication
//   ...
//   end-file
//   crc32 1a2b3c4d                   (CRC-32 of every line before it)
//
// Loading checks the version, that every structural option (environment,
// approximator, skewing, candidate actions, cmac.*, instance.*, case.*, and
// the environment's variable ranges) matches the current configuration, and
// that the file is complete and unchanged (the checksum); each failure is one
// clear std::runtime_error. CRLF line ends read as LF.

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/lib/config.h"

namespace rli {

inline constexpr int kAgentFileVersion = 2;

// The options an agent's learned parameters depend on, with their values.
std::vector<std::pair<std::string, std::string>> structural_options(const ExperimentConfig& c);

// Writes the blocks (one per replication, in order) atomically.
void write_agent_file(const std::filesystem::path& path, const ExperimentConfig& c,
                      const std::vector<std::string>& blocks);

// Reads the blocks, checking the format and the configuration; a file with
// fewer replications than c.replications is an error.
std::vector<std::string> read_agent_file(const std::filesystem::path& path, const ExperimentConfig& c);

}  // namespace rli
