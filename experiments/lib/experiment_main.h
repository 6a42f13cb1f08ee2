#pragma once
// The body shared by the per-experiment mains (double_integrator_cmac, ...):
// configuration from the experiment's INI file and the command line, the
// run with a progress line, trials.csv and summary.json in the output
// folder, and a one-line result on stdout.

#include <string>

namespace rli {

int experiment_main(int argc, char* argv[], const std::string& program, const std::string& description,
                    const std::string& config_file);

}  // namespace rli
