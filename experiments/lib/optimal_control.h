#pragma once
// Finite-horizon dynamic programming on a state grid: the minimum cumulative
// cost of a trial of `horizon` decision steps over a finite action set,
// V_0 = 0, V_k(x) = min_u [c(x, u) + V_{k-1}(x')] with V_{k-1}(x') bilinear
// in the grid values, and c(x, u) including the penalty and no future value
// when the step fails (sections 5.1 and 5.2: a trial ends on failure or after
// its last decision step). The transitions come from a StepModel, in practice
// an environment's own advance(), so the DP cannot drift from the simulator.
// The solution keeps every V_k, so that the greedy policy (one-step lookahead
// on V_{k-1} with k steps to go) can be run in the real environment.

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "experiments/lib/state_grid.h"
#include "rlinterface/real_vector.h"

namespace rli {

// One decision step: advances x under action u; returns the step's cost
// (with the failure penalty when it fails) and sets `terminal` on failure.
using StepModel = std::function<double(RealVector& x, double u, bool& terminal)>;

struct DpProblem {
  StateGrid grid;
  std::vector<double> actions;  // the finite action set, in the order ties are broken (first wins)
  int horizon = 200;            // decision steps of a trial
  StepModel step;
};

class DpSolution {
 public:
  DpSolution(DpProblem problem, std::vector<std::vector<float>> values, std::vector<double> last);

  const DpProblem& problem() const { return problem_; }
  // V_k at x (bilinear), k = 0 .. horizon steps to go.
  double value(int steps_to_go, const RealVector& x) const;
  // The greedy action at x with k >= 1 steps to go: argmin over the actions
  // of c(x, u) + V_{k-1}(x') under the problem's StepModel, the first on ties.
  double greedy_action(int steps_to_go, const RealVector& x) const;
  // Bytes held by the value history.
  std::size_t bytes() const;

 private:
  DpProblem problem_;
  std::vector<std::vector<float>> values_;  // V_1 .. V_{horizon-1} (the lookahead's; float halves the memory)
  std::vector<double> last_;                // V_horizon, in double
};

struct DpStatistics {
  std::size_t transitions = 0;  // grid nodes x actions, each simulated once
  double table_seconds = 0.0;   // simulating them
  double sweep_seconds = 0.0;   // the horizon's backups
};

// Solves `problem`. Every node's backup is
// computed alone, so the result is the same for any number of threads
// (a thread that cannot be started runs in the caller). Throws
// std::invalid_argument on an empty action set, a horizon < 1 or a
// transition table beyond 2^31 entries.
DpSolution solve_finite_horizon(const DpProblem& problem, int threads, DpStatistics* statistics = nullptr);

}  // namespace rli
