// libFuzzer target for the INI configuration parser: the input is
// written to a temporary INI file and read with rli::config_from_file, then
// turned into CMAC parameters and an agent context (tilings, skewing
// exponents, candidate actions: the parsing done before a run starts).
// Documented failures are cli::UsageError (and std::invalid_argument, which
// guarded_main also reports as a usage error); any other exception, a crash
// or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "experiments/lib/cli.h"
#include "experiments/lib/config.h"
#include "experiments/lib/factory.h"

namespace {
const std::string& temp_path() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir != nullptr ? dir : "/tmp") + "/rli_fuzz_config." + std::to_string(::getpid()) + ".ini";
  }();
  return path;
}
struct RemoveAtExit {
  ~RemoveAtExit() { std::remove(temp_path().c_str()); }
} remove_at_exit;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(temp_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    rli::ExperimentConfig c = rli::config_from_file(temp_path());
    (void)rli::make_agent(c, 0);  // the environment, its space and the agent, as a run builds them
  } catch (const rli::cli::UsageError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
