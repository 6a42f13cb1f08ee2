#pragma once
/// \file
/// The pendulum swing-up of section 5.2: a bar of mass m and length l held at
/// one end, theta = 0 upright, dw/dt = 3/4 (alpha + m l g sin theta) / (m l^2),
/// dtheta/dt = w (eq.\ 29); cost (D_2pi theta)^2 + w^2 + alpha^2 with the angle
/// difference taken modulo 2 pi (footnote 11).
///
/// Integration as for the double integrator (doc/DECISIONS.md): `substeps`
/// semi-implicit Euler steps of `dt` per decision step, w first, then theta
/// with the new w, theta wrapped into [-pi, pi) after each step; the cost is
/// the left Riemann sum over the decision step.
/// A trial fails when the angular velocity leaves its bound: |w| > w_bound by
/// default, or w > w_bound as the paper prints it (signed_bound = true).
/// The paper names no penalty for failing here; failure_penalty adds one
/// (2000 by default, the configs' reading; paper_text() has none).

#include <numbers>

#include "rlinterface/environment_description.h"
#include "rlinterface/real_vector.h"
#include "rlinterface/variable_range.h"

namespace rli {

/// The pendulum swing-up's parameters (section 5.2), in SI units: integration,
/// start state, action bounds, physics, failure bound and penalty.
struct PendulumParameters {
  double dt = 0.05;              ///< integration step, s (section 5.2)
  int substeps = 4;              ///< integration steps per decision step
  double theta0 = -std::numbers::pi;  ///< start hanging down
  /// Start angular velocity w, rad/s.
  double omega0 = 0.0;
  /// Lower action bound, alpha_min.
  double alpha_min = -3.0;       ///< action (angular acceleration) bounds
  /// Upper action bound, alpha_max (> alpha_min).
  double alpha_max = 3.0;
  double mass = 1.0 / 3.0;       ///< m
  double length = 1.5;           ///< l
  double gravity = 9.8;          ///< g
  double omega_bound = 2.0 * std::numbers::pi;  ///< fails beyond this
  bool signed_bound = false;     ///< true: fail only when w > w_bound (the paper's literal text)
  double failure_penalty = 2000.0;  ///< extra cost on failing: the configs' reading (doc/DECISIONS.md);
                                    ///< the paper's text names none (paper_text())
  /// Check the bound after every integration step, else once per decision step.
  bool check_every_substep = false;
  /// Throws std::invalid_argument naming the parameter: every value finite,
  /// dt > 0, substeps in 1 to 1000000, alpha_min < alpha_max, mass, length and
  /// omega_bound > 0, gravity and penalty >= 0.
  void validate() const;

  /// Section 5.2 read literally: no failure penalty.
  static PendulumParameters paper_text() {
    PendulumParameters p;
    p.failure_penalty = 0.0;
    return p;
  }
};

/// The pendulum swing-up of section 5.2 as an Environment: sensation
/// (theta, omega), theta periodic in [-pi, pi), action (alpha), reward the
/// negative cost of the decision step (see pendulum.h).
class Pendulum final : public DescribedEnvironment {
 public:
  /// Validates the parameters (PendulumParameters::validate).
  explicit Pendulum(PendulumParameters parameters = {});

  /// (theta0 wrapped into [-pi, pi), omega0).
  std::unique_ptr<Sensation> start_trial() override;
  /// One decision step under the RealAction (alpha), clipped to the bounds;
  /// reward = -cost, or -(cost + failure_penalty) with TERMINAL_STATE when
  /// omega leaves its bound.
  void step(const Action& a, std::unique_ptr<Sensation>& next_s, double& reward) override;
  /// The state variables and the action with their ranges (from the parameters).
  EnvironmentDescription description() const override { return description_of(parameters_); }
  /// The description an environment with parameters `p` gives.
  static EnvironmentDescription description_of(const PendulumParameters& p) {
    return {{state_variable(0, p), state_variable(1, p)}, {action_variable(p)}};
  }

  /// One decision step on x = (theta, omega); returns its cost (no penalty).
  double advance(RealVector& x, double alpha, bool& out_of_bounds) const;

  /// The parameters in force.
  const PendulumParameters& parameters() const { return parameters_; }
  /// State variable i: theta in [-pi, pi], periodic (i = 0), or omega in [-omega_bound, omega_bound].
  static VariableRange state_variable(std::size_t i, const PendulumParameters& p);
  /// The action variable: alpha in [alpha_min, alpha_max].
  static VariableRange action_variable(const PendulumParameters& p);
  /// Number of state variables, (theta, omega).
  static constexpr std::size_t kStateSize = 2;

  /// theta wrapped into [-pi, pi): the modulo-2pi angle difference from 0.
  static double wrap_angle(double theta);

 private:
  bool out_of_bounds(double omega) const;
  PendulumParameters parameters_;
  RealVector x_{0.0, 0.0};
};

}  // namespace rli
