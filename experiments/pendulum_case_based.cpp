// SARSA(lambda) with the case-based approximator on the pendulum swing-up (section 5.2.2, Table 5).
#include "experiments/lib/experiment_main.h"

int main(int argc, char* argv[]) {
  return rli::experiment_main(argc, argv, "pendulum_case_based",
                              "SARSA(lambda) with the case-based approximator on the pendulum swing-up (Table 5); "
                              "--skewing uniform|nonuniform",
                              "pendulum_case_based.ini");
}
