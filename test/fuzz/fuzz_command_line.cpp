// libFuzzer target for the command line of an experiment main: the input is
// split at newlines into arguments and read with rli::load_config (every
// option of every registered component, --config, --help), then the
// environment, its space and the agent are built as a run builds them.
// Documented failures are cli::UsageError and std::invalid_argument (exit
// status 2 in a main); any other exception, a crash, a hang or a sanitizer
// report is a bug.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/lib/cli.h"
#include "experiments/lib/config.h"
#include "experiments/lib/factory.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"fuzz_command_line"};
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    const char ch = static_cast<char>(data[i]);
    if (ch == '\n') {
      args.push_back(current);
      current.clear();
    } else if (ch != '\0') {  // argv strings cannot hold a NUL
      current += ch;
    }
  }
  if (!current.empty()) args.push_back(current);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  try {
    rli::ExperimentConfig c;
    if (rli::load_config(static_cast<int>(args.size()), argv.data(), "fuzz_command_line", "fuzzing", "", c))
      (void)rli::make_agent(c, 0);
  } catch (const rli::cli::UsageError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
