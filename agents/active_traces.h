#pragma once
/// \file
/// Eligibility traces kept as a compact list of the non-zero entries (the
/// efficient implementation the paper points at, section 3.3.2), instead of
/// one trace per weight swept every step. A dense slot table finds a
/// feature's entry in O(1); entries that decay below the cut-off are removed
/// by swap-and-pop. Nothing allocates once the capacity has grown to the
/// working-set size.

#include <cstdint>
#include <vector>

namespace rli {

/// Replacing eligibility traces over numbered features (weights or cases), kept
/// as the list of the non-zero ones so that decay and update cost the number of
/// active traces, not the number of features (see active_traces.h).
class ActiveTraces {
 public:
  /// Slot-table mark of a feature without a trace.
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

  /// Number of features that can carry a trace (may grow, e.g. as cases are added).
  void resize(std::size_t num_features) { slot_.resize(num_features, kNone); }
  /// Number of features that can carry a trace.
  std::size_t num_features() const { return slot_.size(); }

  /// Every trace to zero (the start of a trial).
  void clear() {
    for (std::uint32_t f : features_) slot_[f] = kNone;
    features_.clear();
    values_.clear();
  }

  /// e <- factor * e for every trace; traces below `cutoff` become zero.
  void decay(double factor, double cutoff) {
    std::size_t i = 0;
    while (i < features_.size()) {
      const double v = values_[i] * factor;
      if (v < cutoff) {
        remove_at(i);
      } else {
        values_[i++] = v;
      }
    }
  }

  /// Replacing trace (eqs. 12, 16, 22, 23): e_f <- value.
  void replace(std::uint32_t feature, double value) {
    std::uint32_t& s = slot_[feature];
    if (s == kNone) {
      s = static_cast<std::uint32_t>(features_.size());
      features_.push_back(feature);
      values_.push_back(value);
    } else {
      values_[s] = value;
    }
  }

  /// e_f, 0 for a feature without a trace.
  double get(std::uint32_t feature) const {
    const std::uint32_t s = slot_[feature];
    return s == kNone ? 0.0 : values_[s];
  }

  /// Number of non-zero traces.
  std::size_t size() const { return features_.size(); }
  /// The features with a trace, in no particular order.
  const std::vector<std::uint32_t>& features() const { return features_; }
  /// Their traces, in the order of features().
  const std::vector<double>& values() const { return values_; }

  /// w[f] += step * e_f for every active trace (eqs. 11, 15, 20, 21).
  void add_to(std::vector<double>& w, double step) const {
    const std::size_t n = features_.size();
    for (std::size_t i = 0; i < n; ++i) w[features_[i]] += step * values_[i];
  }

  /// add_to(w, step), then decay(factor, cutoff), in one pass over the list:
  /// the same weights and traces, bit for bit (each weight takes one addition
  /// of its undecayed trace either way), for half the memory traffic.
  void add_to_and_decay(std::vector<double>& w, double step, double factor, double cutoff) {
    std::size_t i = 0;
    while (i < features_.size()) {
      const double e = values_[i];
      w[features_[i]] += step * e;
      const double v = e * factor;
      if (v < cutoff) {
        remove_at(i);  // the last entry, not yet seen, moves to i
      } else {
        values_[i++] = v;
      }
    }
  }

 private:
  void remove_at(std::size_t i) {
    slot_[features_[i]] = kNone;
    const std::size_t last = features_.size() - 1;
    if (i != last) {
      features_[i] = features_[last];
      values_[i] = values_[last];
      slot_[features_[i]] = static_cast<std::uint32_t>(i);
    }
    features_.pop_back();
    values_.pop_back();
  }

  std::vector<std::uint32_t> slot_;
  std::vector<std::uint32_t> features_;
  std::vector<double> values_;
};

}  // namespace rli
