#pragma once
// Turns an ExperimentConfig into the objects of one replication through the
// registry (registry.h): the environment, its description, the state-action
// space the agent works in, and the agent with the replication's own
// generator.

#include <cstdint>
#include <memory>

#include "agents/learning_agent.h"
#include "agents/state_action_space.h"
#include "experiments/lib/config.h"
#include "rlinterface/environment.h"
#include "rlinterface/environment_description.h"

namespace rli {

// A fresh environment of the configured type.
std::unique_ptr<Environment> make_environment(const ExperimentConfig& c);

// Its description; throws cli::UsageError when it has none.
EnvironmentDescription environment_description(const ExperimentConfig& c);

// The description with the configured candidate actions and skewing.
StateActionSpace make_space(const ExperimentConfig& c);

// The configured agent for replication `replication`, its generator seeded
// from (c.seed, replication).
std::unique_ptr<LearningAgent> make_agent(const ExperimentConfig& c, std::uint64_t replication);

}  // namespace rli
