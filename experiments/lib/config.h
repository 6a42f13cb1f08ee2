#pragma once
// The configuration of one experiment: every parameter of Tables 1-5 and of
// the environments, read from an INI file (experiments/configs/) and the
// command line with Boost.program_options. Only experiments/ touches
// program_options; the agents and environments get plain parameter structs.

#include <boost/program_options.hpp>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "lib/memory_agents.h"
#include "agents/sarsa_agent.h"
#include "environments/double_integrator.h"
#include "environments/pendulum.h"

namespace rli {

struct ExperimentConfig {
  std::string environment = "double_integrator";  // double_integrator | pendulum
  std::string approximator = "cmac";              // lqr | cmac | instance_based | case_based
  std::string skewing = "uniform";                // uniform | nonuniform
  std::string skew_exponents = "3,2,2";           // k per variable (state..., action) for nonuniform
  std::string skew_normalisation = "range";       // range | raw
  int replications = 36;
  int trials = 50;
  int report_trial = 0;       // 0: the last trial
  int max_steps = 200;        // decision steps per trial
  bool time_limit_terminal = false;  // treat the step limit as a terminal state (zero future value)
  std::uint64_t seed = 1997;
  int threads = 0;            // 0: all cores
  std::string output;         // result folder
  std::string save_agent;     // write every replication's learned agent here at the end (agent_file.h)
  std::string load_agent;     // start every replication from the agents saved here

  SarsaParameters sarsa;
  int action_levels = 25;
  std::string action_placement = "midpoints";

  DoubleIntegratorParameters double_integrator;
  PendulumParameters pendulum;

  std::string cmac_tilings;   // empty: Table 1's layout over this environment's variables
  int cmac_intervals = 12;
  std::string cmac_offsets = "uniform";
  std::size_t cmac_memory_size = 0;
  bool cmac_wrap_periodic = false;

  InstanceBasedParameters instance;
  CaseBasedParameters case_based;

  // Every option's effective value as text, for the record of the run.
  std::map<std::string, std::string> effective;

  std::string id() const;  // e.g. "double_integrator/cmac/uniform"
  void validate() const;   // throws std::invalid_argument naming the option
};

// All options, bound to the fields of `c`.
boost::program_options::options_description experiment_options(ExperimentConfig& c);

// Reads the command line, then the config file (--config, else
// `default_config` if not empty); command-line values win. Returns false
// when --help was printed. Throws cli::UsageError on any bad input.
bool load_config(int argc, char* argv[], const std::string& program, const std::string& description,
                 const std::string& default_config, ExperimentConfig& c);

// Reads one INI file (no command line) into c, on top of the defaults.
ExperimentConfig config_from_file(const std::string& path,
                                  const std::vector<std::string>& overrides = {});

// The folder holding the paper's configuration files.
std::string config_dir();

}  // namespace rli
