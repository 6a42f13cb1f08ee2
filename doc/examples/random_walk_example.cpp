// A minimal user of the RL-Interface: a one-dimensional random walk
// environment and a random agent, written by subclassing Environment and
// Agent, checked by the conformance suite, driven by a Simulation that
// collects data. Built with the project so it can never rot; it exits
// non-zero if the protocol misbehaves.

#include <cstdio>
#include <memory>

#include "rlinterface/random.h"
#include "rlinterface/real_vector.h"
#include "rlinterface/simulation.h"
#include "rlinterface/testing/conformance.h"

namespace {

// States 1..5, start in the middle; actions -1 or +1; reaching 0 or 6 ends
// the trial with reward 0 or 1.
class RandomWalk final : public rli::Environment {
 public:
  std::unique_ptr<rli::Sensation> start_trial() override {
    position_ = 3;
    return std::make_unique<rli::RealSensation>(rli::RealVector{double(position_)});
  }
  void step(const rli::Action& a, std::unique_ptr<rli::Sensation>& next_s, double& reward) override {
    position_ += rli::real_action(a, 1)[0] > 0.0 ? 1 : -1;
    reward = position_ == 6 ? 1.0 : 0.0;
    if (position_ == 0 || position_ == 6) {
      next_s.reset();  // TERMINAL_STATE
    } else {
      rli::set_real_sensation(next_s, rli::RealVector{double(position_)});
    }
  }

 private:
  int position_ = 3;
};

// Picks -1 or +1 at random; its own generator, seeded by the caller.
class RandomAgent final : public rli::Agent {
 public:
  explicit RandomAgent(std::uint64_t seed) : random_(seed) {}
  std::unique_ptr<rli::Action> start_trial(const rli::Sensation&) override { return act(); }
  std::unique_ptr<rli::Action> step(const rli::Sensation* next_s, double) override {
    if (next_s == rli::TERMINAL_STATE) return nullptr;  // final update would go here
    return act();
  }

 private:
  std::unique_ptr<rli::Action> act() {
    return std::make_unique<rli::RealAction>(rli::RealVector{random_.below(2) ? 1.0 : -1.0});
  }
  rli::Random random_;
};

// Counts terminal transitions and total reward through collect_data.
class CountingSimulation final : public rli::Simulation {
 public:
  void collect_data(const rli::Sensation&, const rli::Action&, const rli::Sensation* next_s,
                    double reward) override {
    total_reward += reward;
    if (next_s == rli::TERMINAL_STATE) ++terminals;
  }
  double total_reward = 0.0;
  long terminals = 0;
};

}  // namespace

int main() {
  // Both pass the conformance suite (the walk is not described: actions come from a sampler).
  try {
    rli::testing::check_environment([] { return std::make_unique<RandomWalk>(); }, {}, [](rli::Random& r) {
      return std::make_unique<rli::RealAction>(rli::RealVector{r.below(2) ? 1.0 : -1.0});
    });
    rli::testing::check_agent([](std::uint64_t seed) { return std::make_unique<RandomAgent>(seed); },
                              [] { return std::make_unique<RandomWalk>(); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "random walk: conformance: %s\n", e.what());
    return 1;
  }

  RandomWalk environment;
  RandomAgent agent(/*seed=*/42);
  CountingSimulation simulation;
  simulation.init(agent, environment);
  simulation.trials(/*num_trials=*/1000, /*max_steps_per_trial=*/1000);
  const double right = simulation.total_reward / 1000.0;
  std::printf("random walk: %ld of 1000 trials ended; %.3f ended on the right (expected 0.5)\n",
              simulation.terminals, right);
  return (simulation.terminals == 1000 && right > 0.4 && right < 0.6) ? 0 : 1;
}
