// SARSA(lambda) with a CMAC on the double integrator (section 5.1.2, Table 1).
#include "experiments/lib/experiment_main.h"

int main(int argc, char* argv[]) {
  return rli::experiment_main(argc, argv, "double_integrator_cmac",
                              "SARSA(lambda) with a CMAC on the double integrator (Table 1); "
                              "--skewing uniform|nonuniform",
                              "double_integrator_cmac.ini");
}
