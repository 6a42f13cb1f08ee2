#pragma once
// Turns an ExperimentConfig into the objects of one replication: the
// environment (wrapped in a TimeLimit when the step limit is terminal) and
// the agent, with the replication's own generator.

#include <cstdint>
#include <memory>
#include <vector>

#include "agents/cmac.h"
#include "lib/agent_factory.h"
#include "lib/config.h"
#include "rlinterface/environment.h"

namespace rli {

// The variables of the configured environment: state variables, then the action.
std::vector<VariableRange> environment_variables(const ExperimentConfig& c);

std::unique_ptr<Environment> make_environment(const ExperimentConfig& c);

// The context every learning agent is built from (skewing, candidates, ...).
AgentContext make_agent_context(const ExperimentConfig& c, std::uint64_t replication);

// The configured agent for replication `replication`.
BuiltAgent make_agent(const ExperimentConfig& c, std::uint64_t replication);

// Table 1's layout over the environment's variables, or the configured one.
CmacParameters make_cmac_parameters(const ExperimentConfig& c);

}  // namespace rli
