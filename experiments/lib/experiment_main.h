#pragma once
// The body of every experiment main, and the library function a user's own
// main calls after registering its environments and approximators
// (registry.h): configuration from an INI file and the command line (every
// option of every registered component, --help, --config, --resume,
// --save-agent, --load-agent), the run with a progress line, trials.csv and
// summary.json in the output folder, and a one-line result on stdout.
// Exit status: 0 success, 1 runtime failure (divergence included), 2 bad
// command line or configuration, 130 interrupted (doc/ROBUSTNESS.md).
//
// `config_file`: the default configuration, read unless --config names
// another: empty for none, an absolute path, or a file of config_dir() (the
// paper's experiments/configs/).

#include <string>

namespace rli {

int experiment_main(int argc, char* argv[], const std::string& program, const std::string& description,
                    const std::string& config_file);

}  // namespace rli
