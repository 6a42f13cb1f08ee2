#pragma once
/// \file
/// A conformance suite for the 1996 protocol, in the spirit of open_spiel's
/// basic tests: a user's test, in any test framework, hands factories of its
/// own Environment or Agent to check_environment / check_agent, which drive
/// fresh objects through trials and throw ConformanceError at the first broken
/// contract. doc/CONFORMANCE.md lists the contracts and what each failure
/// means.
///
/// \code
///   rli::testing::check_environment([] { return std::make_unique<MyEnvironment>(); });
///   rli::testing::check_agent([](std::uint64_t seed) { return std::make_unique<MyAgent>(seed); },
///                             [] { return std::make_unique<MyEnvironment>(); });
/// \endcode
///
/// Both drive three runs in lockstep, so nothing grows with trials x
/// max_steps, and compare them step by step:
///  - check_environment: run 1 hands step() a null next_s; run 2 is a second
///    fresh environment under the same actions (determinism); run 3 hands
///    next_s back holding an earlier sensation overwritten with NaN, as
///    Simulation hands back its spare (sensation reuse). Then, for a
///    DescribedEnvironment, the edge actions, each on a fresh environment.
///  - check_agent: run 1 is the reference; run 2 is a second agent from the
///    same seed on a second fresh environment (determinism); run 3 overwrites
///    every RealSensation with NaN as soon as the agent's call returns (the
///    agent must copy what it keeps). Trials alternate between a cut at
///    max_steps that the agent is not told of (Simulation::trials) and
///    TERMINAL_STATE at max_steps (TimeLimit), besides the environment's own
///    terminal states.
///
/// Every fresh object gets init(0, nullptr) first, as from Simulation::init.

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rlinterface/agent.h"
#include "rlinterface/environment.h"
#include "rlinterface/random.h"

/// The conformance suite: checks a user's Environment or Agent against the
/// contracts of the 1996 protocol (conformance.h, doc/CONFORMANCE.md).
namespace rli::testing {

/// How check_environment and check_agent run: trials, their length, the seed
/// and which range checks apply.
struct ConformanceOptions {
  int trials = 5;                  ///< trials per run; >= 2 also checks a new trial after the end of one
  std::int64_t max_steps = 200;    ///< steps after which the harness ends a trial
  std::uint64_t seed = 1;          ///< the harness's random actions; given to the AgentFactory
  bool check_ranges = true;        ///< sensations, and an agent's actions, inside the described ranges
  double range_tolerance = 1e-9;   ///< absolute slack beyond each range end
  bool check_edge_actions = true;  ///< check_environment: actions at and beyond the action range ends
  /// Throws std::invalid_argument naming the bad option.
  void validate() const;
};

/// The contracts, by the name a ConformanceError carries (and its what()
/// contains). doc/CONFORMANCE.md explains each.
namespace contract {
// Environment
/// init, start_trial and step on an action inside the range do not throw.
inline constexpr std::string_view kEnvironmentNoThrow = "environment does not throw";
/// start_trial returns a non-null sensation.
inline constexpr std::string_view kStartTrialSensation = "start_trial returns a sensation";
/// start_trial works again after a trial ended (TERMINAL_STATE or a cut); environments and agents.
inline constexpr std::string_view kNewTrial = "new trial after a trial ends";
/// A DescribedEnvironment's description() does not throw and passes EnvironmentDescription::validate().
inline constexpr std::string_view kDescriptionValid = "valid description";
/// description() does not change during a trial or between trials.
inline constexpr std::string_view kDescriptionConstant = "constant description";
/// A described environment's sensations are RealSensations of the described state size.
inline constexpr std::string_view kSensationShape = "sensation shape";
/// A RealSensation holds no NaN or infinite value.
inline constexpr std::string_view kFiniteSensation = "finite sensation";
/// Every sensation value lies in its described range (within the tolerance), periodic ones wrapped.
inline constexpr std::string_view kSensationInRange = "sensation in range";
/// Every reward is written and finite.
inline constexpr std::string_view kFiniteReward = "finite reward";
/// step() leaves the caller's current sensation alone and never puts that object into next_s.
inline constexpr std::string_view kCallerSensationUntouched = "caller's sensation untouched";
/// The same results when next_s arrives holding an earlier sensation (the Simulation's spare).
inline constexpr std::string_view kSensationReuse = "sensation reuse";
/// A second fresh environment gives the same sensations and rewards under the same actions.
inline constexpr std::string_view kEnvironmentDeterminism = "deterministic environment";
/// Actions at the range ends are taken; beyond them, clipped to the end or refused with std::invalid_argument.
inline constexpr std::string_view kEdgeActions = "edge actions";
// Agent (kNewTrial too)
/// The agent's init, start_trial and step on a sensation do not throw.
inline constexpr std::string_view kAgentNoThrow = "agent does not throw";
/// start_trial, and step on a sensation other than TERMINAL_STATE, return a non-null action.
inline constexpr std::string_view kActionForSensation = "action for every non-terminal sensation";
/// step(TERMINAL_STATE, reward) does not throw (its return value is ignored).
inline constexpr std::string_view kTerminalAccepted = "TERMINAL_STATE accepted";
/// On a described environment, actions are RealActions of the described action size.
inline constexpr std::string_view kActionShape = "action shape";
/// A RealAction holds no NaN or infinite value.
inline constexpr std::string_view kFiniteAction = "finite action";
/// Every action value lies in its described range (within the tolerance).
inline constexpr std::string_view kActionInRange = "action in range";
/// The same actions when the sensations given are overwritten after each call: the agent copies what it keeps.
inline constexpr std::string_view kAgentCopiesSensations = "agent copies sensations";
/// A second agent from the same seed gives the same actions.
inline constexpr std::string_view kAgentDeterminism = "deterministic agent";
}  // namespace contract

/// A broken contract. what() reads
///   `conformance: "<contract>" violated at trial T, step K: <detail> [<run>]`
/// with trials counted from 0 and step 0 the trial's start_trial.
class ConformanceError : public std::runtime_error {
 public:
  /// The error for `contract` broken at (trial, step), -1 where not applicable; `detail` says how.
  ConformanceError(std::string contract, int trial, std::int64_t step, const std::string& detail);
  /// The broken contract's name, one of the constants in rli::testing::contract.
  const std::string& contract() const noexcept { return contract_; }
  int trial() const noexcept { return trial_; }          ///< -1: before the first trial
  std::int64_t step() const noexcept { return step_; }   ///< -1: outside a trial

 private:
  std::string contract_;
  int trial_;
  std::int64_t step_;
};

/// What a passing check did: a failing one throws instead.
struct ConformanceReport {
  std::vector<std::string> checked;  ///< the contracts exercised (all held)
  std::vector<std::string> skipped;  ///< "<contract>: <why it did not apply>"
  std::int64_t steps = 0;            ///< environment steps taken, all runs together
  int terminal_trials = 0;           ///< run 1's trials that ended with TERMINAL_STATE (check_agent:
                                     ///< also those the harness ended so at max_steps)
  int cut_trials = 0;                ///< run 1's trials cut at max_steps, not terminal
  /// Whether `contract` is among those checked.
  bool was_checked(std::string_view contract) const;
  std::string summary() const;       ///< one line
};

/// Makes a fresh environment at every call.
using EnvironmentFactory = std::function<std::unique_ptr<Environment>()>;
/// Makes a fresh agent from a seed at every call (the same seed must give the same agent).
using AgentFactory = std::function<std::unique_ptr<Agent>(std::uint64_t seed)>;
/// One action for check_environment to apply, drawn from the harness's
/// generator (the same action goes to all three runs).
using ActionSampler = std::function<std::unique_ptr<Action>(Random&)>;

/// Checks the environments `factory` makes. Without a sampler, actions are
/// RealActions uniform in the described action ranges, which needs a
/// DescribedEnvironment. Throws ConformanceError at the first violation,
/// std::invalid_argument on misuse (bad options, an empty factory or one that
/// returns null, no sampler for an environment without a description).
ConformanceReport check_environment(const EnvironmentFactory& factory, const ConformanceOptions& options = {},
                                    const ActionSampler& sampler = {});

/// Checks the agents `agent_factory(options.seed)` makes, acting in
/// environments `environment_factory` makes (which should pass
/// check_environment: an environment fault is reported under the
/// environment's contract). Throws like check_environment.
ConformanceReport check_agent(const AgentFactory& agent_factory, const EnvironmentFactory& environment_factory,
                              const ConformanceOptions& options = {});

}  // namespace rli::testing
