// A user's program against the library added with add_subdirectory: SARSA
// with a CMAC built from the pendulum's description, a few trials.
#include <agents/cmac.h>
#include <agents/sarsa_agent.h>
#include <environments/pendulum.h>
#include <rlinterface/simulation.h>

#include <cstdio>

int main() {
  rli::Pendulum env;
  rli::SarsaAgent<rli::Cmac> agent(rli::SarsaParameters{}, rli::StateActionSpace(env.description(), {24}),
                                   rli::CmacParameters{}, rli::Random(1));
  rli::Simulation sim;
  sim.init(agent, env);
  sim.trials(3, 200);
  std::printf("user_app: %lld steps\n", static_cast<long long>(sim.total_steps()));
  return sim.total_steps() > 0 ? 0 : 1;
}
