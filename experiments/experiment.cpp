// experiment: the generic main over every registered environment and
// approximator (experiments/lib/registry.h). The paper's mains
// (pendulum_cmac, ...) are presets of it: the same command line with one of
// experiments/configs/ as the default configuration.
//   build/experiments/experiment --environment pendulum --approximator case_based --config my.ini
#include "experiments/lib/experiment_main.h"

int main(int argc, char* argv[]) {
  return rli::experiment_main(argc, argv, "experiment",
                              "SARSA(lambda) with any registered approximator on any registered environment "
                              "(--environment, --approximator; --config FILE for an INI file)",
                              "");
}
