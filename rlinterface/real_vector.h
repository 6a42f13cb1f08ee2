#pragma once
/// \file
/// A small real vector stored inline (no heap allocation), and the Sensation
/// and Action that carry one. Every environment and agent of this project
/// speaks these; a user's own classes may define others.

#include <algorithm>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>

#include "rlinterface/sensation.h"

namespace rli {

/// A real vector of at most kCapacity values, stored inline: copying one never
/// allocates, which keeps the per-step sensations and actions cheap.
class RealVector {
 public:
  /// The largest size; a larger one throws std::length_error.
  static constexpr std::size_t kCapacity = 8;

  RealVector() = default;
  /// `size` zeros.
  explicit RealVector(std::size_t size) : size_(checked(size)) {}
  /// The given values, as in RealVector{p, v}.
  RealVector(std::initializer_list<double> values) : size_(checked(values.size())) {
    std::copy(values.begin(), values.end(), data_.begin());
  }
  /// A copy of `values`.
  explicit RealVector(std::span<const double> values) : size_(checked(values.size())) {
    std::copy(values.begin(), values.end(), data_.begin());
  }

  /// Number of values (at most kCapacity).
  std::size_t size() const { return size_; }
  /// Value i, i < size() (unchecked).
  double& operator[](std::size_t i) { return data_[i]; }
  /// Value i, i < size() (unchecked).
  double operator[](std::size_t i) const { return data_[i]; }
  /// The size() values as a span.
  std::span<double> span() { return {data_.data(), size_}; }
  /// The size() values as a span.
  std::span<const double> span() const { return {data_.data(), size_}; }
  /// Pointer to the first value.
  const double* data() const { return data_.data(); }
  /// Pointer to the first value.
  double* data() { return data_.data(); }

  /// Same size and the same values (compared with ==, so NaN differs from itself).
  friend bool operator==(const RealVector& a, const RealVector& b) {
    return a.size_ == b.size_ && std::equal(a.data_.begin(), a.data_.begin() + a.size_, b.data_.begin());
  }

 private:
  static std::size_t checked(std::size_t size) {
    if (size > kCapacity) throw std::length_error("RealVector holds at most 8 values");
    return size;
  }
  std::array<double, kCapacity> data_{};
  std::size_t size_ = 0;
};

/// A sensation that is a real vector: the state of a continuous system.
class RealSensation final : public Sensation {
 public:
  RealSensation() = default;
  /// The sensation carrying state x.
  explicit RealSensation(RealVector x) : x(x) {}
  /// The state, e.g. (p, v) for the double integrator, (theta, omega) for the pendulum.
  RealVector x;
};

/// An action that is a real vector (the paper's actions are one-dimensional).
class RealAction final : public Action {
 public:
  RealAction() = default;
  /// The action carrying u.
  explicit RealAction(RealVector u) : u(u) {}
  /// The action's values, e.g. (a) for the double integrator.
  RealVector u;
};

/// The state of a RealSensation of the expected size, or a clear error.
inline const RealVector& real_state(const Sensation& s, std::size_t expected_size) {
  const auto* rs = dynamic_cast<const RealSensation*>(&s);
  if (rs == nullptr) throw std::invalid_argument("expected a RealSensation");
  if (rs->x.size() != expected_size)
    throw std::invalid_argument("expected a sensation of size " + std::to_string(expected_size));
  return rs->x;
}

/// The action of a RealAction of the expected size, or a clear error.
inline const RealVector& real_action(const Action& a, std::size_t expected_size) {
  const auto* ra = dynamic_cast<const RealAction*>(&a);
  if (ra == nullptr) throw std::invalid_argument("expected a RealAction");
  if (ra->u.size() != expected_size)
    throw std::invalid_argument("expected an action of size " + std::to_string(expected_size));
  return ra->u;
}

/// Writes x into next_s, reusing the sensation it holds when that is a
/// RealSensation (the Simulation hands the previous one back), so a step
/// allocates only when it must.
inline void set_real_sensation(std::unique_ptr<Sensation>& next_s, const RealVector& x) {
  if (auto* reuse = dynamic_cast<RealSensation*>(next_s.get())) {
    reuse->x = x;
  } else {
    next_s = std::make_unique<RealSensation>(x);
  }
}

}  // namespace rli
