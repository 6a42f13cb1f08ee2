#pragma once
/// \file
/// SARSA(lambda) with a one-step search over candidate actions (Figures 1, 2,
/// 6, 7), generic over the function approximator. Implements:
///  - the one-step search: Q at every candidate action, greedy, ties broken
///    uniformly at random; with probability epsilon an action drawn uniformly
///    from [a_min, a_max] instead (the epsilon-greedy policy, section 3.2);
///  - the TD(lambda) update of eqs. 6-7 with the traces the approximator
///    keeps (replacing traces, eqs. 12, 16, 22-23), in Figure 7's order:
///    accumulate the gradient at (x, u), act, choose u', learn with
///    delta = r + gamma Q(x', u') - Q(x, u), both evaluated with the current
///    weights;
///  - the skewing function applied to every state-action point (Figure 7);
///    when the space's state skewing adapts (agents/adaptive_skewing.h), the
///    agent keeps the histograms and maps: it counts every state it learns
///    from and, between trials, rebuilds the maps and moves the
///    approximator's cases or tiles with them (RemapsStates, ResamplesStates);
///  - on TERMINAL_STATE (a failure) the target is r alone: zero future value
///    (doc/DECISIONS.md, "terminal backup"). A trial cut at the step limit is
///    not terminal: the last update bootstraps from Q(x', u') as usual.
///
/// The hot path (one-step search and update) makes no virtual call and no
/// allocation; the virtual Agent interface is crossed once per step, where the
/// 1996 protocol hands the simulation a new Action: one small allocation per
/// step, outside the search.

#include <cmath>
#include <concepts>
#include <cstdint>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/adaptive_skewing.h"
#include "agents/approximator.h"
#include "agents/learning_agent.h"
#include "agents/skewing.h"
#include "agents/state_action_space.h"
#include "rlinterface/random.h"
#include "rlinterface/real_vector.h"

namespace rli {

/// The learning parameters of SARSA(lambda) (section 3.2, Tables 1-5).
struct SarsaParameters {
  double alpha = 0.1;    ///< learning rate (Tables 1-5)
  double gamma = 0.99;   ///< discount factor
  double lambda = 0.7;   ///< trace decay
  double epsilon = 0.0;  ///< exploration probability (the paper uses 0)
  double trace_cutoff = 1e-4;  ///< traces below this are dropped (doc/DECISIONS.md)
  bool learning = true;        ///< false: act greedily (epsilon-greedy) without updating anything
  /// Throws std::invalid_argument naming the parameter: alpha > 0, gamma,
  /// lambda and epsilon in [0, 1], trace_cutoff in [0, 1).
  void validate() const;
};

/// Thrown when a Q estimate or a TD error stops being finite.
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <StateActionApproximator Approximator>
/// SARSA(lambda) with the one-step search over candidate actions (Figures 1,
/// 2, 6, 7), over any StateActionApproximator (see sarsa_agent.h).
///
/// The sensations are RealSensations of space.state_size() values, the
/// actions RealActions of one value; states and actions are skewed before the
/// approximator sees them. Throws DivergenceError when a Q estimate or a TD
/// error stops being finite.
class SarsaAgent final : public LearningAgent {
 public:
  /// The agent over `space` with an approximator built from its parameters
  /// in the space's skewed coordinates, so that the approximator, the
  /// candidates and the skewing cannot disagree:
  /// \code
  /// SarsaAgent<Cmac> agent(sarsa, StateActionSpace(env.description()), CmacParameters{}, Random(seed));
  /// \endcode
  template <class ApproximatorParameters>
    requires std::constructible_from<Approximator, const ApproximatorParameters&, const StateActionSpace&>
  SarsaAgent(SarsaParameters parameters, const StateActionSpace& space,
             const ApproximatorParameters& approximator_parameters, Random random)
      : SarsaAgent(parameters, space, Approximator(approximator_parameters, space), random) {}

  /// The agent with an approximator the caller built over
  /// space.skewed_ranges() and space.skewed_candidates() (in that order).
  /// Its number of candidates, and its point size when it reports one, are
  /// checked against the space; the rest is the caller's promise.
  SarsaAgent(SarsaParameters parameters, const StateActionSpace& space, Approximator approximator, Random random)
      : parameters_(parameters),
        approximator_(std::move(approximator)),
        candidates_(space.candidates()),
        skewing_(space.skewing()),
        state_size_(space.state_size()),
        action_min_(space.action().lo),
        action_max_(space.action().hi),
        random_(random),
        q_(candidates_.size()),
        ties_(candidates_.size()),
        point_(space.size()),
        next_point_(space.size()),
        gamma_lambda_(parameters.gamma * parameters.lambda) {
    parameters_.validate();
    if (space.adaptive_skewing()) {
      adaptive_.emplace(*space.adaptive_skewing(), space.state_ranges());
      adapting_ = parameters_.learning;
      use_adaptive_maps();
    }
    plain_learning_ = parameters_.learning && !adapting_;
    if (approximator_.num_candidates() != candidates_.size())
      throw std::invalid_argument("SarsaAgent: the approximator has " + std::to_string(approximator_.num_candidates()) +
                                  " candidate actions, the space " + std::to_string(candidates_.size()));
    if constexpr (requires(const Approximator& a) { a.point_size(); }) {
      if (approximator_.point_size() != space.size())
        throw std::invalid_argument("SarsaAgent: the approximator's points have " +
                                    std::to_string(approximator_.point_size()) + " variables, the space " +
                                    std::to_string(space.size()));
    }
  }

  /// Clears the traces and returns the one-step search's action for the first
  /// state (its traces set when learning).
  std::unique_ptr<Action> start_trial(const Sensation& s) override {
    if (adapting_ && adaptive_->start_trial()) reskew();  // between trials only
    approximator_.begin_trial();
    const RealVector& x = real_state(s, state_size_);
    if (adapting_) adaptive_->record(x.span());  // every state learned from is counted
    const double u = choose(x, point_);
    if (parameters_.learning) visit();
    return make_action(u);
  }

  /// The TD(lambda) update of the last pair with delta = r + gamma Q(x', u') -
  /// Q(x, u) (eqs.\ 6-7), and the next action. On TERMINAL_STATE the target is r
  /// alone and the result is null; with learning off, only the action.
  std::unique_ptr<Action> step(const Sensation* next_s, double reward) override {
    // One test on the fixed skewing's learning path, as before the adaptive skewing.
    if (!plain_learning_) {
      if (!parameters_.learning) {  // evaluation: the greedy policy, nothing updated
        if (next_s == TERMINAL_STATE) return nullptr;
        return make_action(choose(real_state(*next_s, state_size_), point_));
      }
      if (next_s != TERMINAL_STATE) adaptive_->record(real_state(*next_s, state_size_).span());  // adapting
    }
    const double q_t = visited_value();  // Q(x, u) with the current weights
    if (next_s == TERMINAL_STATE) {
      learn(reward - q_t);  // zero future value at a failure
      return nullptr;
    }
    const double u = choose(real_state(*next_s, state_size_), next_point_);
    const double delta = reward + parameters_.gamma * chosen_q_ - q_t;
    if constexpr (FusesTraceDecay<Approximator>) {
      // The update and the next visit's trace decay in one pass (approximator.h).
      if (!std::isfinite(delta)) check_finite(delta);
      approximator_.update_and_decay(parameters_.alpha * delta, gamma_lambda_, parameters_.trace_cutoff);
      point_.swap(next_point_);
      visit_decayed();
    } else {
      learn(delta);
      point_.swap(next_point_);
      visit();
    }
    return make_action(u);
  }

  /// The function approximator.
  Approximator& approximator() { return approximator_; }
  /// The function approximator.
  const Approximator& approximator() const { return approximator_; }
  /// The learning parameters.
  const SarsaParameters& parameters() const { return parameters_; }
  /// The skewing in use: the space's, with the adaptive maps on the state variables.
  const Skewing& skewing() const { return skewing_; }
  /// The adaptive skewing's histograms and maps, or null when the space's skewing is fixed.
  const AdaptiveSkewing* adaptive_skewing() const { return adaptive_ ? &*adaptive_ : nullptr; }

  // LearningAgent: the memory and the learned parameters (weights or cases).
  std::size_t num_cases() const override { return approximator_.num_cases(); }
  std::size_t cases_refused() const override {
    if constexpr (requires(const Approximator& a) { a.cases_refused(); }) return approximator_.cases_refused();
    return 0;
  }
  bool memory_full() const override {
    if constexpr (requires(const Approximator& a) { a.memory_full(); }) return approximator_.memory_full();
    return false;
  }
  bool savable() const override { return SavableApproximator<Approximator>; }
  // With adaptive skewing the maps follow the approximator's block: the
  // cases' positions and the tiles' meaning depend on them.
  void save(std::ostream& out) const override {
    if constexpr (SavableApproximator<Approximator>) {
      approximator_.save(out);
      if (adaptive_) adaptive_->save(out);
    } else {
      LearningAgent::save(out);
    }
  }
  void load(std::istream& in) override {
    if constexpr (SavableApproximator<Approximator>) {
      approximator_.load(in);
      if (adaptive_) {
        adaptive_->load(in);
        use_adaptive_maps();
      }
    } else {
      LearningAgent::load(in);
    }
  }

 private:
  /// The epsilon-greedy one-step search at state x. Writes the skewed point
  /// of the chosen action into `point`, its Q into chosen_q_, and returns the
  /// unskewed action.
  double choose(const RealVector& x, std::vector<double>& point) {
    skewing_.apply(x.span(), std::span<double>(point.data(), state_size_));
    if (parameters_.epsilon > 0.0 && random_.uniform() < parameters_.epsilon) {
      const double u = random_.uniform(action_min_, action_max_);
      point[state_size_] = skewing_[state_size_](u);
      chosen_q_ = approximator_.value(point.data());
      chosen_candidate_ = kExploratory;
      check_finite(chosen_q_);
      return u;
    }
    approximator_.evaluate_candidates(point.data(), q_.data());
    double best = q_[0];
    std::size_t n_ties = 0;
    for (std::size_t c = 0; c < q_.size(); ++c) {
      if (q_[c] > best) {
        best = q_[c];
        n_ties = 0;
      }
      if (q_[c] == best) ties_[n_ties++] = c;
    }
    check_finite(best);
    const std::size_t pick = n_ties == 1 ? ties_[0] : ties_[random_.below(n_ties)];
    point[state_size_] = approximator_skewed_candidate(pick);
    chosen_q_ = q_[pick];
    chosen_candidate_ = pick;
    return candidates_[pick];
  }

  /// Replacing traces at point_, the pair just chosen.
  void visit() {
    if constexpr (ReusesSearch<Approximator>) {
      if (chosen_candidate_ != kExploratory) {
        approximator_.visit_candidate(chosen_candidate_, gamma_lambda_, parameters_.trace_cutoff);
        return;
      }
    }
    approximator_.visit(point_.data(), gamma_lambda_, parameters_.trace_cutoff);
  }

  /// visit() after update_and_decay() (FusesTraceDecay).
  void visit_decayed() {
    if constexpr (ReusesSearch<Approximator>) {
      if (chosen_candidate_ != kExploratory) {
        approximator_.visit_candidate_decayed(chosen_candidate_);
        return;
      }
    }
    approximator_.visit_decayed(point_.data());
  }

  /// Q at point_ (the last visited pair) with the current weights.
  double visited_value() {
    if constexpr (ReusesSearch<Approximator>) {
      return approximator_.visited_value();
    } else {
      return approximator_.value(point_.data());
    }
  }

  /// The adaptive maps as the state variables' skewing functions.
  void use_adaptive_maps() {
    for (std::size_t i = 0; i < state_size_; ++i) skewing_.set(i, adaptive_->function(i));
  }

  /// The maps were rebuilt: the state skewing becomes the new maps, and an
  /// approximator with positions in the state space moves them, each
  /// through the old map's inverse to the raw state and forward through the
  /// new map, so every case keeps its raw position; one with parameters at
  /// fixed skewed places (the CMAC) resamples them from the same raw states.
  void reskew() {
    const Skewing old = skewing_;
    use_adaptive_maps();
    if (!adaptive_->parameters().reproject) return;
    if constexpr (RemapsStates<Approximator>) {
      approximator_.remap_states([&](double* state) {
        for (std::size_t i = 0; i < state_size_; ++i) state[i] = skewing_[i](old[i].inverse(state[i]));
      });
    } else if constexpr (ResamplesStates<Approximator>) {
      approximator_.resample_states([&](double* state) {
        for (std::size_t i = 0; i < state_size_; ++i) state[i] = old[i](skewing_[i].inverse(state[i]));
      });
    }
  }

  double approximator_skewed_candidate(std::size_t c) const { return skewing_[state_size_](candidates_[c]); }

  void learn(double delta) {
    if (!std::isfinite(delta)) check_finite(delta);
    approximator_.update(parameters_.alpha * delta);
  }

  static void check_finite(double v) {
    if (!std::isfinite(v)) {
      std::ostringstream m;
      m << "diverged: a Q estimate or TD error became " << v;
      throw DivergenceError(m.str());
    }
  }

  static std::unique_ptr<Action> make_action(double u) { return std::make_unique<RealAction>(RealVector{u}); }

  SarsaParameters parameters_;
  Approximator approximator_;
  std::vector<double> candidates_;
  Skewing skewing_;
  std::size_t state_size_;
  double action_min_, action_max_;
  Random random_;
  std::vector<double> q_;
  std::vector<std::size_t> ties_;
  std::vector<double> point_, next_point_;
  double gamma_lambda_;
  double chosen_q_ = 0.0;
  static constexpr std::size_t kExploratory = static_cast<std::size_t>(-1);
  std::size_t chosen_candidate_ = kExploratory;  ///< index of the chosen action, or kExploratory
  std::optional<AdaptiveSkewing> adaptive_;  ///< the state's maps, when the space's skewing adapts
  bool adapting_ = false;                    ///< adaptive and learning: states are counted, maps rebuilt
  bool plain_learning_ = false;              ///< learning, and not adapting
};

}  // namespace rli
