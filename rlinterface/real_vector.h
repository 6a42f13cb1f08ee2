#pragma once
// A small real vector stored inline (no heap allocation), and the Sensation
// and Action that carry one. Every environment and agent of this project
// speaks these; a user's own classes may define others.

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

class RealVector {
 public:
  static constexpr std::size_t kCapacity = 8;

  RealVector() = default;
  explicit RealVector(std::size_t size) : size_(checked(size)) {}
  RealVector(std::initializer_list<double> values) : size_(checked(values.size())) {
    std::copy(values.begin(), values.end(), data_.begin());
  }
  explicit RealVector(std::span<const double> values) : size_(checked(values.size())) {
    std::copy(values.begin(), values.end(), data_.begin());
  }

  std::size_t size() const { return size_; }
  double& operator[](std::size_t i) { return data_[i]; }
  double operator[](std::size_t i) const { return data_[i]; }
  std::span<double> span() { return {data_.data(), size_}; }
  std::span<const double> span() const { return {data_.data(), size_}; }
  const double* data() const { return data_.data(); }
  double* data() { return data_.data(); }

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

// A sensation that is a real vector: the state of a continuous system.
class RealSensation final : public Sensation {
 public:
  RealSensation() = default;
  explicit RealSensation(RealVector x) : x(x) {}
  RealVector x;
};

// An action that is a real vector (the paper's actions are one-dimensional).
class RealAction final : public Action {
 public:
  RealAction() = default;
  explicit RealAction(RealVector u) : u(u) {}
  RealVector u;
};

// The state of a RealSensation of the expected size, or a clear error.
inline const RealVector& real_state(const Sensation& s, std::size_t expected_size) {
  const auto* rs = dynamic_cast<const RealSensation*>(&s);
  if (rs == nullptr) throw std::invalid_argument("expected a RealSensation");
  if (rs->x.size() != expected_size)
    throw std::invalid_argument("expected a sensation of size " + std::to_string(expected_size));
  return rs->x;
}

// The action of a RealAction of the expected size, or a clear error.
inline const RealVector& real_action(const Action& a, std::size_t expected_size) {
  const auto* ra = dynamic_cast<const RealAction*>(&a);
  if (ra == nullptr) throw std::invalid_argument("expected a RealAction");
  if (ra->u.size() != expected_size)
    throw std::invalid_argument("expected an action of size " + std::to_string(expected_size));
  return ra->u;
}

// Writes x into next_s, reusing the sensation it holds when that is a
// RealSensation (the Simulation hands the previous one back), so a step
// allocates only when it must.
inline void set_real_sensation(std::unique_ptr<Sensation>& next_s, const RealVector& x) {
  if (auto* reuse = dynamic_cast<RealSensation*>(next_s.get())) {
    reuse->x = x;
  } else {
    next_s = std::make_unique<RealSensation>(x);
  }
}

}  // namespace rli
