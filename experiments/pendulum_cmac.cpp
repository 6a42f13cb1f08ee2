// SARSA(lambda) with a CMAC on the pendulum swing-up (section 5.2.1, Table 4).
#include "experiments/lib/experiment_main.h"

int main(int argc, char* argv[]) {
  return rli::experiment_main(argc, argv, "pendulum_cmac",
                              "SARSA(lambda) with a CMAC on the pendulum swing-up (Table 4); "
                              "--skewing uniform|nonuniform",
                              "pendulum_cmac.ini");
}
