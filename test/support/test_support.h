#pragma once
// What several test suites set up alike: the paper's two tasks as the
// memory-based approximators see them, a candidate grid, and a simulation
// that sums a trial's cost.

#include <numbers>
#include <vector>

#include "agents/candidate_actions.h"
#include "rlinterface/simulation.h"
#include "rlinterface/variable_range.h"

namespace rli::test_support {

// The double integrator's point (p, v, a), every variable in [-1, 1].
inline std::vector<VariableRange> double_integrator_ranges() {
  return {{"p", -1.0, 1.0, false}, {"v", -1.0, 1.0, false}, {"a", -1.0, 1.0, false}};
}

// The pendulum's point (theta periodic, omega, alpha).
inline std::vector<VariableRange> pendulum_ranges() {
  const double pi = std::numbers::pi;
  return {{"theta", -pi, pi, true}, {"omega", -2.0 * pi, 2.0 * pi, false}, {"alpha", -3.0, 3.0, false}};
}

// 25 candidate actions at the cell midpoints of [lo, hi] (the configs' placement).
inline std::vector<double> candidates(double lo = -1.0, double hi = 1.0) {
  return candidate_actions(25, lo, hi, ActionPlacement::midpoints);
}

// A simulation that sums the cost (the negated rewards) of what it runs.
class CostSimulation final : public Simulation {
 public:
  void collect_data(const Sensation&, const Action&, const Sensation*, double r) override { cost -= r; }
  double cost = 0.0;
};

}  // namespace rli::test_support
