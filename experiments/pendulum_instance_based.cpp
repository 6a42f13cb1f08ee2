// SARSA(lambda) with the instance-based approximator on the pendulum swing-up (section 5.2.2).
#include "experiments/lib/experiment_main.h"

int main(int argc, char* argv[]) {
  return rli::experiment_main(argc, argv, "pendulum_instance_based",
                              "SARSA(lambda) with the instance-based approximator on the pendulum swing-up (the paper's failed attempt); "
                              "--skewing uniform|nonuniform",
                              "pendulum_instance_based.ini");
}
