#pragma once
/// \file
/// What the SARSA agent requires of a function approximator over the joint
/// state-action space (CMAC, instance-based, case-based). Points are given
/// in skewed coordinates: state variables first, then the action.
///
/// \code{.unparsed}
///   value(point)                       Q at one state-action point
///   evaluate_candidates(state, q)      Q at every candidate action of the
///                                      one-step search (the candidates are
///                                      fixed at construction)
///   begin_trial()                      clear the eligibility traces
///   visit(point, decay, cutoff)        e <- decay * e (entries below cutoff
///                                      dropped), then replacing traces at
///                                      the visited point; a memory-based
///                                      approximator may add a case here
///   update(step)                       parameters += step * e (step = alpha delta)
///   num_cases()                        memory size (0 for a CMAC)
/// and optionally (SavableApproximator, for --save-agent / --load-agent)
///   save(ostream), load(istream)       the learned parameters, exactly
/// \endcode
///
/// value() and evaluate_candidates() are not const: they may use the
/// approximator's scratch space (the memory-based ones gather neighbours
/// there) and record the search (ReusesSearch: visit_candidate(c) refers to
/// the candidates of the last evaluate_candidates() call). An approximator
/// therefore serves one agent, and one thread, at a time; the queries that
/// are truly const (Cmac::value, the traces, the weights) are marked so.

#include <concepts>
#include <cstddef>
#include <functional>
#include <istream>
#include <ostream>

namespace rli {

template <class A>
/// What SarsaAgent requires of a function approximator over the joint
/// state-action space: value, evaluate_candidates, begin_trial, visit, update,
/// num_candidates and num_cases (see approximator.h). Cmac, InstanceBased,
/// CaseBased and NaiveCmac model it.
concept StateActionApproximator = requires(A& a, const A& ca, const double* p, double* q, double d) {
  { a.value(p) } -> std::convertible_to<double>;
  a.evaluate_candidates(p, q);
  a.begin_trial();
  a.visit(p, d, d);
  a.update(d);
  { ca.num_candidates() } -> std::convertible_to<std::size_t>;
  { ca.num_cases() } -> std::convertible_to<std::size_t>;
};

/// Optionally: a visit of a candidate of the last one-step search that reuses
/// what the search found (the CMAC's tiles, the memory-based approximators'
/// neighbours of the state), and Q at the last visited point from what the
/// visit found. Both give exactly what visit(point) and value(point) give;
/// they only save searching again. The order is the agent's:
/// evaluate_candidates(x), then visit_candidate(c) for one of its
/// candidates (update() may come between), then visited_value() until the
/// next visit. visited_value() may use scratch space, like value().
template <class A>
concept ReusesSearch = requires(A& a, std::size_t c, double d) {
  a.visit_candidate(c, d, d);
  { a.visited_value() } -> std::convertible_to<double>;
};

/// Optionally: an approximator that fuses the update with the next visit's
/// trace decay: update_and_decay(step, decay, cutoff) is update(step) followed
/// by the decay visit() starts with, and visit_decayed(point) /
/// visit_candidate_decayed(c) are visit() / visit_candidate() without that
/// decay. The agent calls them in that order only, so the results are the
/// same bit for bit; one pass over the traces is saved per step.
template <class A>
concept FusesTraceDecay = requires(A& a, const double* p, std::size_t c, double d) {
  a.update_and_decay(d, d, d);
  a.visit_decayed(p);
  a.visit_candidate_decayed(c);
};

/// Optionally: an approximator that stores positions in the state space
/// (the memory-based ones' cases) moves them when the state's skewing changes
/// (the adaptive skewing, agents/adaptive_skewing.h): f rewrites a state, in
/// skewed coordinates, from the old skewing's to the new one's.
template <class A>
concept RemapsStates = requires(A& a, const std::function<void(double*)>& f) { a.remap_states(f); };

/// Optionally: an approximator whose parameters sit at fixed places of the
/// skewed space (the CMAC's tiles) resamples them when the state's skewing
/// changes: g rewrites a state from the new skewing's coordinates to the old
/// one's, and each parameter takes the value the old ones had at the same
/// raw state. An approximator with neither keeps its parameters as they are.
template <class A>
concept ResamplesStates = requires(A& a, const std::function<void(double*)>& g) { a.resample_states(g); };

template <class A>
/// A StateActionApproximator that also saves and loads its learned parameters
/// exactly (agents/learned_state.h), for --save-agent / --load-agent.
concept SavableApproximator = StateActionApproximator<A> && requires(A& a, const A& ca, std::ostream& os,
                                                                      std::istream& is) {
  ca.save(os);
  a.load(is);
};

}  // namespace rli
