#pragma once
// A user's own environment: the mountain car (Moore 1990; Sutton 1996;
// Sutton & Barto 1998, example 8.2) with a continuous thrust u in [-1, 1]:
//   v <- clip(v + 0.001 u - 0.0025 cos(3 p), -0.07, 0.07)
//   p <- clip(p + v, -1.2, 0.5), v = 0 when the car hits the left wall,
// reward -1 per step, TERMINAL_STATE when p reaches 0.5. It describes its
// variables (rli::DescribedEnvironment), so the library can build a learning
// agent for it and check it with the conformance suite.

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <rlinterface/environment_description.h>
#include <rlinterface/real_vector.h>

namespace example {

struct MountainCarParameters {
  double thrust = 0.001;    // velocity change per unit of action and step
  double gravity = 0.0025;  // the hill's pull: -gravity cos(3 p)
  double p0 = -0.5;         // start position (at rest, in the valley)
  void validate() const {
    if (!(thrust > 0.0) || !std::isfinite(thrust)) throw std::invalid_argument("thrust must be > 0");
    if (!(gravity >= 0.0) || !std::isfinite(gravity)) throw std::invalid_argument("gravity must be >= 0");
    if (!(p0 >= -1.2 && p0 < 0.5)) throw std::invalid_argument("p0 must be in [-1.2, 0.5)");
  }
};

class MountainCar final : public rli::DescribedEnvironment {
 public:
  explicit MountainCar(MountainCarParameters p = {}) : p_(p) { p_.validate(); }

  std::unique_ptr<rli::Sensation> start_trial() override {
    x_ = rli::RealVector{p_.p0, 0.0};
    return std::make_unique<rli::RealSensation>(x_);
  }

  void step(const rli::Action& a, std::unique_ptr<rli::Sensation>& next_s, double& reward) override {
    const double u = std::clamp(rli::real_action(a, 1)[0], -1.0, 1.0);
    double v = std::clamp(x_[1] + p_.thrust * u - p_.gravity * std::cos(3.0 * x_[0]), -0.07, 0.07);
    double p = x_[0] + v;
    if (p < -1.2) {
      p = -1.2;
      v = 0.0;
    }
    reward = -1.0;
    if (p >= 0.5) {  // the goal: the trial ends
      next_s.reset();
      return;
    }
    x_ = rli::RealVector{p, v};
    rli::set_real_sensation(next_s, x_);
  }

  rli::EnvironmentDescription description() const override {
    return {{{"p", -1.2, 0.5}, {"v", -0.07, 0.07}}, {{"u", -1.0, 1.0}}};
  }

 private:
  MountainCarParameters p_;
  rli::RealVector x_{0.0, 0.0};
};

}  // namespace example
