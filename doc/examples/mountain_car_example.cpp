// A user's environment learned by the library's agent: SARSA(lambda) with a
// CMAC (Table 1's layout over the car's variables), built from the
// environment's description in one call, driven by rli::Simulation, after
// both pass the conformance suite. Exits non-zero unless the steps per trial
// fall from the time-out to under 200 within 100 trials (mean of 4 seeds).
#include <cstdio>
#include <memory>
#include <vector>

#include <agents/cmac.h>
#include <agents/sarsa_agent.h>
#include <rlinterface/simulation.h>
#include <rlinterface/testing/conformance.h>

#include "mountain_car.h"

namespace {

constexpr int kTrials = 100;
constexpr int kTimeOut = 500;  // steps after which a trial is cut (the first trial takes longer)
constexpr int kSeeds = 4;

rli::SarsaParameters sarsa() {
  rli::SarsaParameters s;
  s.alpha = 0.5;
  s.gamma = 1.0;   // the classic undiscounted task; Q starts at 0, optimistic for rewards of -1
  s.lambda = 0.9;
  return s;
}

std::unique_ptr<rli::SarsaAgent<rli::Cmac>> make_agent(const rli::EnvironmentDescription& d, std::uint64_t seed) {
  // 3 candidate thrusts: -1, 0, 1 (the end points of the range and its middle).
  const rli::StateActionSpace space(d, {/*levels=*/3, rli::ActionPlacement::endpoints});
  rli::CmacParameters cmac;  // empty layout: Table 1's 12:p,v,u;12:p,v;6:p;6:v
  cmac.intervals = 8;
  return std::make_unique<rli::SarsaAgent<rli::Cmac>>(sarsa(), space, cmac, rli::Random(seed));
}

}  // namespace

int main() {
  const rli::EnvironmentDescription d = example::MountainCar().description();
  try {
    rli::testing::check_environment([] { return std::make_unique<example::MountainCar>(); });
    rli::testing::check_agent([&](std::uint64_t seed) { return make_agent(d, seed); },
                              [] { return std::make_unique<example::MountainCar>(); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mountain_car_example: conformance: %s\n", e.what());
    return 1;
  }

  std::vector<double> steps(kTrials, 0.0);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    example::MountainCar env;
    auto agent = make_agent(d, static_cast<std::uint64_t>(seed));
    rli::Simulation sim;
    sim.init(*agent, env);
    for (int t = 0; t < kTrials; ++t) {
      sim.trials(1, kTimeOut);
      steps[static_cast<std::size_t>(t)] += static_cast<double>(sim.trial_steps()) / kSeeds;
    }
  }
  double last10 = 0.0;
  for (int t = kTrials - 10; t < kTrials; ++t) last10 += steps[static_cast<std::size_t>(t)] / 10.0;
  for (int t : {1, 10, 25, 50, 100}) std::printf("trial %3d: %7.1f steps (mean of %d seeds)\n", t, steps[t - 1], kSeeds);
  std::printf("last 10 trials: %.1f steps\n", last10);
  if (steps[0] != kTimeOut) {
    std::fprintf(stderr, "mountain_car_example: the first trial should run to the time-out\n");
    return 1;
  }
  if (!(last10 < 200.0)) {
    std::fprintf(stderr, "mountain_car_example: not learned: %.1f steps per trial at the end\n", last10);
    return 1;
  }
  return 0;
}
