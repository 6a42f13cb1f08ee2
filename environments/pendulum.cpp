#include "environments/pendulum.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "rlinterface/format_number.h"

namespace rli {

void PendulumParameters::validate() const {
  // Every value finite (see DoubleIntegratorParameters::validate).
  auto bad = [](const char* name, double v, const std::string& accepted) {
    throw std::invalid_argument(std::string(name) + " = " + format_number(v) + " is out of range; accepted: " + accepted);
  };
  for (const auto& [name, v] :
       {std::pair{"dt", dt}, {"theta0", theta0}, {"omega0", omega0}, {"alpha_min", alpha_min}, {"alpha_max", alpha_max},
        {"mass", mass}, {"length", length}, {"gravity", gravity}, {"omega_bound", omega_bound},
        {"failure_penalty", failure_penalty}})
    if (!std::isfinite(v)) bad(name, v, "a finite number");
  if (!(dt > 0.0)) bad("dt", dt, "> 0");
  if (substeps < 1 || substeps > 1000000) bad("substeps", substeps, "1 to 1000000");
  if (!(alpha_min < alpha_max)) bad("alpha_min", alpha_min, "< alpha_max = " + format_number(alpha_max));
  if (!(mass > 0.0)) bad("mass", mass, "> 0");
  if (!(length > 0.0)) bad("length", length, "> 0");
  if (!(gravity >= 0.0)) bad("gravity", gravity, ">= 0");
  if (!(omega_bound > 0.0)) bad("omega_bound", omega_bound, "> 0");
  if (!(failure_penalty >= 0.0)) bad("failure_penalty", failure_penalty, ">= 0");
}

Pendulum::Pendulum(PendulumParameters parameters) : parameters_(parameters) { parameters_.validate(); }

VariableRange Pendulum::state_variable(std::size_t i, const PendulumParameters& p) {
  if (i == 0) return {"theta", -std::numbers::pi, std::numbers::pi, true};
  return {"omega", -p.omega_bound, p.omega_bound, false};
}

VariableRange Pendulum::action_variable(const PendulumParameters& p) {
  return {"alpha", p.alpha_min, p.alpha_max, false};
}

double Pendulum::wrap_angle(double theta) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double w = std::fmod(theta + std::numbers::pi, two_pi);
  if (w < 0.0) w += two_pi;
  return w - std::numbers::pi;
}

bool Pendulum::out_of_bounds(double omega) const {
  return parameters_.signed_bound ? omega > parameters_.omega_bound
                                  : std::abs(omega) > parameters_.omega_bound;
}

std::unique_ptr<Sensation> Pendulum::start_trial() {
  x_ = RealVector{wrap_angle(parameters_.theta0), parameters_.omega0};
  return std::make_unique<RealSensation>(x_);
}

double Pendulum::advance(RealVector& x, double alpha, bool& out) const {
  const auto& P = parameters_;
  alpha = std::clamp(alpha, P.alpha_min, P.alpha_max);
  const double ml = P.mass * P.length;
  const double inertia = 0.75 / (ml * P.length);  // 3/4 * 1/(m l^2), eq. 29
  double theta = x[0], omega = x[1], cost = 0.0;
  out = false;
  for (int i = 0; i < P.substeps; ++i) {
    const double d = wrap_angle(theta);
    cost += (d * d + omega * omega + alpha * alpha) * P.dt;
    omega += inertia * (alpha + ml * P.gravity * std::sin(theta)) * P.dt;
    theta = wrap_angle(theta + omega * P.dt);
    if (P.check_every_substep && out_of_bounds(omega)) {
      out = true;
      break;
    }
  }
  if (out_of_bounds(omega)) out = true;
  x[0] = theta;
  x[1] = omega;
  return cost;
}

void Pendulum::step(const Action& action, std::unique_ptr<Sensation>& next_s, double& reward) {
  bool out = false;
  const double cost = advance(x_, real_action(action, 1)[0], out);
  if (out) {
    reward = -(cost + parameters_.failure_penalty);
    next_s.reset();
    return;
  }
  reward = -cost;
  set_real_sensation(next_s, x_);
}

}  // namespace rli
