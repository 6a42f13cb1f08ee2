#pragma once
/// \file
/// The Linear-Quadratic Regulator of section 5.1.1 as an Agent: the optimal
/// policy u* = -K (x - x_d) + u_d (eq.\ 27) for a linear system (A, B) with
/// quadratic cost (Q, R), clipped to the action bounds. It does not learn.

#include <Eigen/Core>

#include "agents/riccati.h"
#include "agents/learning_agent.h"
#include "rlinterface/real_vector.h"

namespace rli {

/// A linear system dx/dt = A x + B u with quadratic cost x^T Q x + u^T R u
/// (section 5.1.1), its goal and its action bounds.
struct LqrParameters {
  /// The system matrix (n x n): dx/dt = A x + B u.
  Eigen::MatrixXd A, B, Q, R;
  /// \var LqrParameters::B
  /// The input matrix (n x m).
  /// \var LqrParameters::Q
  /// The state cost weight (n x n, positive semi-definite).
  /// \var LqrParameters::R
  /// The action cost weight (m x m, positive definite).
  Eigen::VectorXd x_desired;  ///< goal state x_d (zero if empty)
  Eigen::VectorXd u_desired;  ///< action holding the goal, u_d (zero if empty)
  /// Lower and upper action bounds (unbounded if empty).
  Eigen::VectorXd u_min, u_max;  ///< action bounds (unbounded if empty)

  /// The double integrator of section 5.1 in this project's state order
  /// (p, v): dp/dt = v, dv/dt = a, cost p^2 + a^2, a in [-1, 1].
  static LqrParameters double_integrator();

  /// The cart-pole of Barto, Sutton & Anderson (1983) linearised about the
  /// upright position at rest, in the state order (x, x', theta, theta'),
  /// M = m_c + m, L = l (4/3 - m / M):
  ///   theta'' = (g / L) theta - F / (M L),
  ///   x''     = -(m l g / (M L)) theta + (1 + m l / (M L)) F / M;
  /// cost by Bryson's rule on the failure bounds, Q = diag(1/x_bound^2, 0,
  /// 1/theta_bound^2, 0), R = 1/force_max^2; F in [-force_max, force_max].
  static LqrParameters cart_pole(double gravity, double cart_mass, double pole_mass, double half_length,
                                 double force_max, double x_bound, double theta_bound);
};

/// The LQR baseline of section 5.1.1 as an Agent: u* = -K (x - x_d) + u_d
/// (eq.\ 27), clipped to the bounds. It learns nothing, so the LearningAgent
/// defaults apply.
class LqrAgent final : public LearningAgent {  // it learns nothing: the defaults
 public:
  /// Solves the Riccati equation for `parameters` (solve_lqr); throws
  /// std::invalid_argument on mismatched sizes or more than 8 variables, and
  /// std::runtime_error when no stabilising solution exists.
  explicit LqrAgent(LqrParameters parameters);

  /// The policy's action for the first sensation (a RealSensation of n values).
  std::unique_ptr<Action> start_trial(const Sensation& s) override;
  /// The policy's action for next_s; null on TERMINAL_STATE. The reward is ignored.
  std::unique_ptr<Action> step(const Sensation* next_s, double reward) override;

  /// The Riccati solution P, the gain K and the residual.
  const LqrSolution& solution() const { return solution_; }
  /// The policy at state x: -K (x - x_d) + u_d, clipped to [u_min, u_max].
  RealVector act(const RealVector& x) const;

 private:
  LqrParameters parameters_;
  LqrSolution solution_;
};

}  // namespace rli
