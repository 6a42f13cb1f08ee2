#pragma once
/// \file
/// The instance-based function approximator of section 3.3.3 over the joint
/// state-action space (the agent gives points in skewed coordinates, state
/// variables first, then the action variables).
///
/// A case is C_i = (x_i, u_i, Q_i, e_i). For a query point q:
/// \code{.unparsed}
///   NN_q = { C_i : d_i <= tau_k }                                (eq. 13)
///   Q(q) = sum_{i in NN_q} K(d_i) / sum_{j in NN_q} K(d_j) Q_i   (eq. 14)
///   K(d) = exp(-d^2 / tau_k^2)   (or exp(-d^2 / tau_k), Table 2)
///   Q_i += alpha delta e_i, for every case with a trace           (eq. 15)
///   e_i  = K(d_i) / sum_j K(d_j) on NN of the visited point,
///          lambda gamma e_i elsewhere (replacing traces)          (eq. 16)
/// \endcode
/// d is the Euclidean distance (Table 2), on raw or range-normalised
/// coordinates, periodic variables optionally wrapped (doc/MEMORY_BASED.md).
/// Q with no neighbour is 0, like a CMAC's initial weights.
///
/// Case addition (doc/MEMORY_BASED.md, "where cases are added"): at visit(),
/// i.e. at the state-action pair the agent commits to, a case is created at
/// the point when the nearest case is farther than tau_d (d_min > tau_d).
/// Queries of the one-step search (evaluate_candidates, value) never add
/// cases. The new case starts at 0 or at the current estimate, and is added
/// before (default) or after the visit's traces are set. Memory is bounded
/// by max_cases; beyond it no case is added and cases_refused() counts the
/// visits that wanted one.
///
/// Neighbour search: a uniform grid over the state variables (default; one
/// state lookup serves all candidate actions of the one-step search) or a
/// scan of the whole memory. Both give the same neighbours, summed in index
/// order, hence bit-identical values and runs.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "agents/case_memory.h"
#include "agents/memory_kernel.h"
#include "rlinterface/variable_range.h"

namespace rli {

/// The instance-based approximator's parameters (section 3.3.3, Table 2).
///
/// The defaults are the reading the paper's configs use (Table 2's kernel,
/// squared thresholds, range-normalised distances: doc/MEMORY_BASED.md);
/// paper_text() is the text's literal reading, which does not learn.
struct InstanceBasedParameters {
  double tau_d = 0.06;   ///< density threshold: a case is added when d_min > tau_d (Table 2)
  double tau_k = 0.06;   ///< smoothing parameter: neighbours d <= tau_k, kernel width (Table 2)
  // The defaults are the reading the paper's configs use (Table 2's kernel,
  // squared thresholds, range-normalised distances: doc/MEMORY_BASED.md);
  // paper_text() is the text's literal reading, which does not learn.
  KernelForm kernel = KernelForm::exp_d2_tau;         ///< exp(-d^2/tau) as Table 2 prints; the text: exp(-d^2/tau^2)
  ThresholdMode threshold = ThresholdMode::squared;   ///< tau_d, tau_k compared with d^2 (the text: with d)
  DistanceScaling scaling = DistanceScaling::range;   ///< range-normalised distances (the text: raw variables)
  bool wrap_periodic = true;                          ///< minimum-image differences on periodic variables
  NewCaseValue initial_value = NewCaseValue::zero;    ///< a new case's Q: 0 or the current estimate
  CaseAddition addition = CaseAddition::before;       ///< new case among the visit's neighbours, or not
  std::size_t max_cases = 100000;                     ///< memory bound
  NeighbourSearch search = NeighbourSearch::grid;     ///< grid over the state variables | brute
  void validate() const;  ///< throws std::invalid_argument naming the parameter

  /// Section 3.3.3 read literally: exp(-d^2/tau^2), d compared with tau,
  /// distances on the raw variables, no wrapping.
  static InstanceBasedParameters paper_text();
};

class StateActionSpace;

/// The instance-based approximator: cases over the joint state-action space,
/// Q a kernel-weighted average of the neighbours' values (section 3.3.3,
/// eqs.\ 13-16; see instance_based.h).
class InstanceBased {
 public:
  /// The parameters type, for generic code (SarsaAgent's constructor).
  using Parameters = InstanceBasedParameters;
  /// Over a state-action space: its skewed ranges and candidates.
  InstanceBased(InstanceBasedParameters parameters, const StateActionSpace& space);
  /// `ranges`: every variable of the point in the coordinates the
  /// approximator sees (after skewing); `candidates`: the action part of
  /// every candidate point of the one-step search, row after row.
  InstanceBased(InstanceBasedParameters parameters, std::vector<VariableRange> ranges, std::size_t state_size,
                std::vector<double> candidates);

  /// Number of candidate actions of the one-step search.
  std::size_t num_candidates() const { return num_candidates_; }
  /// Number of cases in memory.
  std::size_t num_cases() const { return memory_.num_cases(); }
  /// Variables per state-action point: the state variables, then the action variables.
  std::size_t point_size() const { return dims_; }
  /// Number of state variables.
  std::size_t state_size() const { return state_size_; }

  /// Q at a state-action point (eqs. 13-14).
  double value(const double* point);
  /// Q at every candidate action (the state's neighbours are looked up once).
  void evaluate_candidates(const double* state, double* q);
  /// The same by calling value() per candidate (reference for tests).
  void evaluate_candidates_naive(const double* state, double* q);

  /// Clears the eligibility traces (the start of a trial).
  void begin_trial() { memory_.begin_trial(); }
  /// e <- decay e (below cutoff dropped); a case at `point` if its nearest
  /// case is farther than tau_d; replacing traces on NN(point) (eq.\ 16).
  void visit(const double* point, double decay, double cutoff);
  /// visit() at (the last evaluate_candidates() state, candidate c), from
  /// the neighbours that search found (ReusesSearch, approximator.h).
  void visit_candidate(std::size_t c, double decay, double cutoff);
  /// Q at the last visited point (eq. 14 over the neighbours the visit found).
  double visited_value() const { return weighted_mean(memory_.visited()); }
  /// Q_i += step e_i (eq. 15), step = alpha delta.
  void update(double step) { memory_.update(step); }
  /// Moves every case's state: f rewrites a state (state_size() values, in
  /// the approximator's coordinates) in place; the grid is rebuilt
  /// (RemapsStates, approximator.h; the adaptive skewing).
  void remap_states(const std::function<void(double*)>& f);

  // Memory.
  /// max_cases cases are stored: visit() adds no more.
  bool memory_full() const { return memory_.full(); }
  /// Visits that wanted a new case while the memory was full.
  std::size_t cases_refused() const { return memory_.cases_refused(); }
  /// Adds a case at `point` (approximator coordinates) with value q, whatever
  /// tau_d says; returns its index, or throws std::length_error when full.
  std::uint32_t add_case(const double* point, double q);
  /// The cases within tau_k of `point`, by index (ascending).
  void neighbours(const double* point, std::vector<std::uint32_t>& out);
  /// Case i's point in search coordinates (scaled, wrapped).
  const double* case_coordinates(std::size_t i) const { return memory_.position(i); }

  /// The cases (agents/learned_state.h); load() replaces the memory.
  void save(std::ostream& out) const;
  /// Replaces the memory with the cases save() wrote; throws std::runtime_error
  /// on a malformed or mismatched block.
  void load(std::istream& in);

  /// The cases' values Q_i, by index.
  std::vector<double>& values() { return memory_.values(); }
  /// The cases' values Q_i, by index.
  const std::vector<double>& values() const { return memory_.values(); }
  /// The current eligibility traces, by case index.
  const ActiveTraces& traces() const { return memory_.traces(); }
  /// The parameters it was built with.
  const InstanceBasedParameters& parameters() const { return parameters_; }

 private:
  double state_distance2(const double* c, const double* z) const;
  double full_distance2(const double* c, const double* z, double state_d2) const;
  /// The cases within radius2 of z (whole point, or its state part only), in index order.
  const std::vector<Neighbour>& gather(const double* z, double radius2, bool state_only);
  /// Eq. 14 over the given neighbours: their kernel-weighted mean value (0 for none).
  double weighted_mean(const std::vector<Neighbour>& near) const;
  /// A new case's value from the visit's neighbours (initial_value).
  void initial_value(const std::vector<Neighbour>& near, double* q0) const;
  /// Extends case_candidate_ to every case (cases are only ever appended,
  /// and their action coordinates never move).
  void index_case_actions();
  /// Replacing traces on the visit's neighbours (eq. 16).
  void set_traces(const std::vector<Neighbour>& near, double cutoff);

  InstanceBasedParameters parameters_;
  std::vector<VariableRange> ranges_;
  std::size_t state_size_, dims_;
  std::size_t num_candidates_;
  SearchCoordinates space_;
  GaussianKernel kernel_;
  double radius_k2_, radius_d2_;       ///< squared radii of tau_k and tau_d
  std::vector<double> candidates_;         ///< candidates' action parts, approximator coordinates
  std::vector<double> candidate_actions_;  ///< the same in search coordinates
  CaseMemory memory_;                      ///< cases at joint points, one value Q_i each
  /// Scratch, reused every call (no allocation in steady state).
  std::vector<double> z_;
  /// The last one-step search: its point (search coordinates; the action
  /// part that of the last candidate visited), the state's neighbours.
  std::vector<double> search_z_;
  std::vector<Neighbour> searched_;
  bool reuse_search_ = false;  ///< tau_d within tau_k: the search's neighbours cover a visit's
  std::vector<double> weights_;
  std::vector<double> sum_w_, sum_wq_;  ///< per candidate, for the one-step search
  bool sorted_candidates_ = false;              ///< one action variable, candidates ascending
  /// With sorted candidates: (u_i - u_c)^2 in search coordinates, row i, column c.
  std::vector<double> action_d2_;
  /// Per case: the candidate whose action its action equals exactly, or -1.
  std::vector<std::int32_t> case_candidate_;
};

}  // namespace rli
