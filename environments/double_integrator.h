#pragma once
/// \file
/// The double integrator of section 5.1: a unit mass on a line, dp/dt = v,
/// dv/dt = a (eqs.\ 24-25), cost p^2 + a^2 (Q = diag(0, 1) on [v p], R = 1).
///
/// Integration (doc/DECISIONS.md, "integration and cost"): each decision step
/// holds the action for `substeps` Euler steps of `dt`, updating v first and
/// then p with the new v (semi-implicit Euler); the decision step's cost is
/// the left Riemann sum of the quadratic cost, sum (p^2 + a^2) dt, with p
/// taken before each integration step. This reading reproduces the paper's
/// LQR figure of 1.4293 (Table 6, "Optimal").
/// The sensation is (p, v); the action (a), clipped to [a_min, a_max].

#include "rlinterface/environment_description.h"
#include "rlinterface/real_vector.h"
#include "rlinterface/variable_range.h"

namespace rli {

/// The double integrator's parameters (section 5.1): integration, start
/// state, action bounds, state bounds and failure penalty.
struct DoubleIntegratorParameters {
  double dt = 0.05;              ///< integration step, s (section 5.1)
  int substeps = 4;              ///< integration steps per decision step
  double p0 = 1.0;               ///< start position
  double v0 = 0.0;               ///< start velocity
  /// Lower action bound, a_min.
  double a_min = -1.0;           ///< action bounds
  /// Upper action bound, a_max (> a_min).
  double a_max = 1.0;
  double p_bound = 1.0;          ///< out of bounds when |p| > p_bound ...
  double v_bound = 1.0;          ///< ... or |v| > v_bound
  double failure_penalty = 50.0; ///< extra cost on leaving the bounds (section 5.1)
  bool check_every_substep = false;  ///< bounds after every integration step, else once per decision step
  /// Throws std::invalid_argument naming the parameter: every value finite,
  /// dt > 0, substeps in 1 to 1000000, a_min < a_max, bounds > 0, penalty >= 0.
  void validate() const;
};

/// The double integrator of section 5.1 as an Environment: sensation (p, v),
/// action (a), reward the negative cost of the decision step (see
/// double_integrator.h for the integration).
///
/// A trial ends with TERMINAL_STATE when |p| > p_bound or |v| > v_bound, the
/// reward then including -failure_penalty.
class DoubleIntegrator final : public DescribedEnvironment {
 public:
  /// Validates the parameters (DoubleIntegratorParameters::validate).
  explicit DoubleIntegrator(DoubleIntegratorParameters parameters = {});

  /// (p0, v0).
  std::unique_ptr<Sensation> start_trial() override;
  /// One decision step under the RealAction (a), clipped to [a_min, a_max];
  /// reward = -cost, or -(cost + failure_penalty) with TERMINAL_STATE when the
  /// state leaves its bounds.
  void step(const Action& a, std::unique_ptr<Sensation>& next_s, double& reward) override;
  /// The state variables and the action with their ranges (from the parameters).
  EnvironmentDescription description() const override { return description_of(parameters_); }
  /// The description an environment with parameters `p` gives.
  static EnvironmentDescription description_of(const DoubleIntegratorParameters& p) {
    return {{state_variable(0, p), state_variable(1, p)}, {action_variable(p)}};
  }

  /// The value-level transition behind step(): advances `x` = (p, v) by one
  /// decision step under action `a` (clipped); returns the decision step's
  /// cost (without the penalty) and sets `out_of_bounds`.
  double advance(RealVector& x, double a, bool& out_of_bounds) const;

  /// The parameters in force.
  const DoubleIntegratorParameters& parameters() const { return parameters_; }
  /// State variable i: p in [-p_bound, p_bound] (i = 0) or v in [-v_bound, v_bound].
  static VariableRange state_variable(std::size_t i, const DoubleIntegratorParameters& p);
  /// The action variable: a in [a_min, a_max].
  static VariableRange action_variable(const DoubleIntegratorParameters& p);
  /// Number of state variables, (p, v).
  static constexpr std::size_t kStateSize = 2;

 private:
  DoubleIntegratorParameters parameters_;
  RealVector x_{0.0, 0.0};
};

}  // namespace rli
