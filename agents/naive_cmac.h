#pragma once
/// \file
/// The straightforward CMAC: the baseline the benchmark suite
/// (experiments/bench) measures the fast Cmac against, and the reference the
/// equivalence test (test/test_naive_equivalence.cpp) checks it with.
///
/// Same tilings, same weights, same arithmetic as Cmac, but none of its
/// shortcuts:
///  - the one-step search evaluates every tiling for every candidate action
///    (Cmac::value at each candidate point; no action-free partial sum);
///  - the eligibility traces are a dense array with one entry per weight,
///    and every entry is decayed every step (e <- factor e, zero below the
///    cut-off, exactly as ActiveTraces::decay computes it);
///  - the update sweeps every weight.
///
/// The results are bit-identical to Cmac's: the update skips zero traces,
/// because w + step * 0.0 would turn a -0.0 weight into +0.0, and each weight
/// is updated independently, so the sweep order does not matter.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "agents/cmac.h"
#include "agents/state_action_space.h"

namespace rli {

/// The CMAC without its shortcuts: the benchmark baseline and the equivalence
/// reference for Cmac, bit-identical to it (see naive_cmac.h).
class NaiveCmac {
 public:
  /// The parameters type, as Cmac's.
  using Parameters = CmacParameters;
  /// Over a state-action space, as Cmac(parameters, space).
  NaiveCmac(CmacParameters parameters, const StateActionSpace& space)
      : NaiveCmac(parameters.groups.empty() ? with_paper_layout(parameters, space.state_size()) : parameters,
                  space.skewed_ranges(), space.state_size(), space.skewed_candidates()) {}
  /// Over explicit ranges and candidates, as the Cmac constructor of the same arguments.
  NaiveCmac(CmacParameters parameters, std::vector<VariableRange> ranges, std::size_t state_size,
            std::vector<double> candidates)
      : cmac_(std::move(parameters), std::move(ranges), state_size, candidates),
        state_size_(state_size),
        candidates_(std::move(candidates)),
        traces_(cmac_.num_weights(), 0.0),
        tiles_(cmac_.num_tilings()),
        point_(cmac_.point_size(), 0.0),
        trace_value_(1.0 / static_cast<double>(cmac_.num_tilings())) {}

  /// `p` with Table 1's layout over `state_size` state variables and one action.
  static CmacParameters with_paper_layout(CmacParameters p, std::size_t state_size) {
    p.groups = CmacParameters::paper_layout(state_size, 1, p.intervals);
    return p;
  }

  /// As Cmac::num_tilings().
  std::size_t num_tilings() const { return cmac_.num_tilings(); }
  /// As Cmac::num_weights().
  std::size_t num_weights() const { return cmac_.num_weights(); }
  /// As Cmac::num_candidates().
  std::size_t num_candidates() const { return cmac_.num_candidates(); }
  /// As Cmac::point_size().
  std::size_t point_size() const { return cmac_.point_size(); }
  /// 0: a CMAC's memory does not grow.
  std::size_t num_cases() const { return 0; }

  /// Q at a state-action point (eq. 10), as Cmac::value().
  double value(const double* point) const { return cmac_.value(point); }

  /// Every tiling of every candidate point, one candidate after the other.
  void evaluate_candidates(const double* state, double* q) {
    const std::size_t action_size = point_.size() - state_size_;
    std::copy_n(state, state_size_, point_.begin());
    for (std::size_t c = 0; c < cmac_.num_candidates(); ++c) {
      std::copy_n(candidates_.begin() + static_cast<std::ptrdiff_t>(c * action_size), action_size,
                  point_.begin() + static_cast<std::ptrdiff_t>(state_size_));
      q[c] = cmac_.value(point_.data());
    }
  }

  /// Every trace to zero (a dense sweep).
  void begin_trial() { std::fill(traces_.begin(), traces_.end(), 0.0); }

  /// Every trace decayed (dense sweep), then replacing traces on F(point).
  void visit(const double* point, double decay, double cutoff) {
    for (double& e : traces_) {
      const double v = e * decay;
      e = v < cutoff ? 0.0 : v;
    }
    cmac_.active_tiles(point, tiles_.data());
    for (std::uint32_t f : tiles_) traces_[f] = trace_value_;
  }

  /// w <- w + step e over every weight (zero traces skipped: see naive_cmac.h).
  void update(double step) {
    std::vector<double>& w = cmac_.weights();
    const std::size_t n = w.size();
    for (std::size_t f = 0; f < n; ++f)
      if (traces_[f] != 0.0) w[f] += step * traces_[f];
  }

  /// The weights, as Cmac::weights().
  const std::vector<double>& weights() const { return cmac_.weights(); }
  /// The dense traces, one per weight.
  const std::vector<double>& traces() const { return traces_; }
  /// The Cmac that holds the tile geometry and the weights.
  const Cmac& cmac() const { return cmac_; }

 private:
  Cmac cmac_;  ///< tile geometry and weights; its own traces stay unused
  std::size_t state_size_;
  std::vector<double> candidates_;  ///< the candidates' action parts, row after row
  std::vector<double> traces_;      ///< one per weight
  std::vector<std::uint32_t> tiles_;
  std::vector<double> point_;
  double trace_value_;
};

}  // namespace rli
