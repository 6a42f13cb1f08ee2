// SARSA(lambda) with the instance-based approximator on the double integrator (section 5.1.3, Table 2).
#include "experiments/lib/experiment_main.h"

int main(int argc, char* argv[]) {
  return rli::experiment_main(argc, argv, "double_integrator_instance_based",
                              "SARSA(lambda) with the instance-based approximator on the double integrator (Table 2); "
                              "--skewing uniform|nonuniform",
                              "double_integrator_instance_based.ini");
}
