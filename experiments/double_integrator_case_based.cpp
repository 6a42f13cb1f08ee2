// SARSA(lambda) with the case-based approximator on the double integrator (section 5.1.4, Table 3).
#include "experiments/lib/experiment_main.h"

int main(int argc, char* argv[]) {
  return rli::experiment_main(argc, argv, "double_integrator_case_based",
                              "SARSA(lambda) with the case-based approximator on the double integrator (Table 3); "
                              "--skewing uniform|nonuniform",
                              "double_integrator_case_based.ini");
}
