// libFuzzer target for agent-file loading (--load-agent): the input
// is written to a temporary file and read with rli::read_agent_file for a
// small CMAC and a small instance-based configuration, then every block is
// loaded into a fresh agent. Documented failures are std::runtime_error
// (read_agent_file and the approximators' load); any other exception, a
// crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "experiments/lib/agent_file.h"
#include "experiments/lib/config.h"
#include "experiments/lib/factory.h"

namespace {
const std::string& temp_path() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr ? dir : "/tmp") + "/rli_fuzz_agent." + std::to_string(::getpid()) + ".txt";
  }();
  return path;
}
struct RemoveAtExit {
  ~RemoveAtExit() { std::remove(temp_path().c_str()); }
} remove_at_exit;

// The configurations of the seed corpus (test/fuzz/corpus/agent_file/).
const std::vector<rli::ExperimentConfig>& configs() {
  static const std::vector<rli::ExperimentConfig> c = [] {
    const std::string dir = rli::config_dir();
    return std::vector<rli::ExperimentConfig>{
        rli::config_from_file(dir + "/double_integrator_cmac.ini",
                              {"--replications", "2", "--cmac.tilings", "2:p,a", "--cmac.intervals", "2"}),
        rli::config_from_file(dir + "/double_integrator_instance_based.ini", {"--replications", "2"})};
  }();
  return c;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(temp_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  for (const auto& c : configs()) {
    try {
      const auto blocks = rli::read_agent_file(temp_path(), c);
      for (std::size_t r = 0; r < blocks.size(); ++r) {
        auto agent = rli::make_agent(c, r);
        std::istringstream in(blocks[r]);
        agent->load(in);
      }
    } catch (const std::runtime_error&) {
    }
  }
  return 0;
}
