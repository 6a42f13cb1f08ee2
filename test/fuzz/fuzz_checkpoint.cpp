// libFuzzer target for the replication checkpoints read by --resume: the
// input is written as <tmp>/replications/r0.csv and read with
// rli::load_replication for a small CMAC configuration (the one of the seed
// corpus, test/fuzz/corpus/checkpoint/). The documented failure is
// rli::CheckpointError; any other exception, a crash or a sanitizer report is
// a bug. Mutations rarely pass the checksum, so the seeds include a
// truncated and a CRLF copy to reach the reader's other paths.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "experiments/lib/checkpoint.h"
#include "experiments/lib/config.h"

namespace {
const std::filesystem::path& temp_folder() {
  static const std::filesystem::path path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::filesystem::path(dir != nullptr ? dir : "/tmp") / ("rli_fuzz_checkpoint." + std::to_string(::getpid()));
  }();
  return path;
}
struct RemoveAtExit {
  ~RemoveAtExit() {
    std::error_code ec;
    std::filesystem::remove_all(temp_folder(), ec);
  }
} remove_at_exit;

const rli::ExperimentConfig& config() {
  static const rli::ExperimentConfig c = rli::config_from_file(
      rli::config_dir() + "/double_integrator_cmac.ini",
      {"--trials", "3", "--max_steps", "5", "--cmac.tilings", "2:p,a", "--cmac.intervals", "2"});
  return c;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = rli::checkpoint_file(temp_folder(), 0);
  std::filesystem::create_directories(file.parent_path());
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)rli::load_replication(file, config(), 0);
  } catch (const rli::CheckpointError&) {
  }
  return 0;
}
