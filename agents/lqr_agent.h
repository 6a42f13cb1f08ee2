#pragma once
// The Linear-Quadratic Regulator of section 5.1.1 as an Agent: the optimal
// policy u* = -K (x - x_d) + u_d (eq. 27) for a linear system (A, B) with
// quadratic cost (Q, R), clipped to the action bounds. It does not learn.

#include <Eigen/Dense>

#include "agents/riccati.h"
#include "agents/learning_agent.h"
#include "rlinterface/real_vector.h"

namespace rli {

struct LqrParameters {
  Eigen::MatrixXd A, B, Q, R;
  Eigen::VectorXd x_desired;  // goal state x_d (zero if empty)
  Eigen::VectorXd u_desired;  // action holding the goal, u_d (zero if empty)
  Eigen::VectorXd u_min, u_max;  // action bounds (unbounded if empty)

  // The double integrator of section 5.1 in this project's state order
  // (p, v): dp/dt = v, dv/dt = a, cost p^2 + a^2, a in [-1, 1].
  static LqrParameters double_integrator();
};

class LqrAgent final : public LearningAgent {  // it learns nothing: the defaults
 public:
  explicit LqrAgent(LqrParameters parameters);

  std::unique_ptr<Action> start_trial(const Sensation& s) override;
  std::unique_ptr<Action> step(const Sensation* next_s, double reward) override;

  const LqrSolution& solution() const { return solution_; }
  RealVector act(const RealVector& x) const;

 private:
  LqrParameters parameters_;
  LqrSolution solution_;
};

}  // namespace rli
