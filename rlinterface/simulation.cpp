#include "rlinterface/simulation.h"

#include <stdexcept>
#include <utility>

namespace rli {

void Simulation::init(Agent& agent, Environment& environment, int argc, char* argv[]) {
  agent_ = &agent;
  environment_ = &environment;
  environment.init(argc, argv);
  agent.init(argc, argv);
  in_trial_ = false;
}

void Simulation::require_init() const {
  if (agent_ == nullptr || environment_ == nullptr)
    throw std::logic_error("Simulation: init(agent, environment) must be called first");
}

void Simulation::start_trial() {
  require_init();
  sensation_ = environment_->start_trial();
  if (!sensation_) throw std::logic_error("Environment::start_trial returned no sensation");
  action_ = agent_->start_trial(*sensation_);
  if (!action_) throw std::logic_error("Agent::start_trial returned no action");
  in_trial_ = true;
  trial_steps_ = 0;
  ++trial_count_;
}

bool Simulation::step_once() {
  std::unique_ptr<Sensation> next = std::move(spare_);
  double reward = 0.0;
  environment_->step(*action_, next, reward);
  collect_data(*sensation_, *action_, next.get(), reward);
  ++trial_steps_;
  ++total_steps_;
  if (!next) {  // TERMINAL_STATE: the agent still makes its final update.
    agent_->step(TERMINAL_STATE, reward);
    in_trial_ = false;
    return true;
  }
  std::unique_ptr<Action> next_action = agent_->step(next.get(), reward);
  if (!next_action) throw std::logic_error("Agent::step returned no action on a non-terminal sensation");
  spare_ = std::exchange(sensation_, std::move(next));
  action_ = std::move(next_action);
  return false;
}

void Simulation::steps(std::int64_t num_steps) {
  require_init();
  for (std::int64_t i = 0; i < num_steps; ++i) {
    if (!in_trial_) start_trial();
    step_once();
  }
}

void Simulation::trials(std::int64_t num_trials, std::int64_t max_steps_per_trial) {
  require_init();
  if (max_steps_per_trial <= 0)
    throw std::invalid_argument("Simulation::trials: max_steps_per_trial must be > 0");
  for (std::int64_t t = 0; t < num_trials; ++t) {
    start_trial();
    while (in_trial_ && trial_steps_ < max_steps_per_trial) step_once();
    in_trial_ = false;  // cut off (not terminal) or terminated
  }
}

void Simulation::collect_data(const Sensation&, const Action&, const Sensation*, double) {}

}  // namespace rli
