#pragma once
// The optimal baseline of an experiment's task: the trial of the paper's
// environments (the double integrator of section 5.1, the pendulum swing-up
// of section 5.2) with the configuration's parameters, start state, trial
// length and a finite action set, solved by finite-horizon dynamic
// programming (optimal_control.h) with the environment's own advance() as
// the model, and the greedy policy on the DP value then run for one trial in
// a fresh environment of the same configuration. The simulated cost is the
// reported optimum; the DP value at the start state is its estimate.

#include <memory>
#include <string>
#include <vector>

#include "agents/state_action_space.h"
#include "experiments/lib/config.h"
#include "experiments/lib/optimal_control.h"

namespace rli {

// What the optimum is computed for: a configuration's environment, trial
// length (max_steps) and start state, and an action set.
struct OptimalTask {
  ExperimentConfig config;       // environment, its parameters, max_steps
  CandidateActions actions;      // the action set (levels, placement) in the environment's action range
  int nodes0 = 0, nodes1 = 0;    // grid nodes along the two state variables
};

// The default grid per environment: the one `make run` uses (doc/OPTIMAL.md).
void default_grid(const std::string& environment, int& nodes0, int& nodes1);

// One decision step of the simulated greedy trial.
struct TrajectoryPoint {
  double time = 0.0;
  RealVector state;
  double action = 0.0;          // NaN on the final row (no action there)
  double cumulative_cost = 0.0; // before this step's cost
};

struct OptimalResult {
  std::string grid;                  // e.g. "theta 301 x omega 301"
  std::vector<std::string> state_names;
  std::string action_name;
  std::vector<double> actions;       // the action set
  double dp_value = 0.0;             // V_horizon at the start state
  double cost = 0.0;                 // the simulated greedy trial's cumulative cost
  int steps = 0;
  bool in_bounds = false;
  std::vector<TrajectoryPoint> trajectory;  // every decision step, then the final state
  DpStatistics statistics;
  double simulate_seconds = 0.0;
  double wall_seconds = 0.0;         // all of it
};

// The environments with an optimal baseline (the StepModel needs their advance()).
bool has_optimal_baseline(const std::string& environment);

// Throws cli::UsageError for an environment without a baseline or a grid
// outside 3 to 100000 nodes per variable; std::invalid_argument from the solver.
OptimalResult compute_optimum(const OptimalTask& task, int threads);

}  // namespace rli
