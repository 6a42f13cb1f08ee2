#include "environments/double_integrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "rlinterface/format_number.h"

namespace rli {

void DoubleIntegratorParameters::validate() const {
  // Every value finite: an infinite bound or step would pass as a result
  // (a CMAC of one tile, an infinite cost) instead of being refused here.
  auto bad = [](const char* name, double v, const std::string& accepted) {
    throw std::invalid_argument(std::string(name) + " = " + format_number(v) + " is out of range; accepted: " + accepted);
  };
  for (const auto& [name, v] : {std::pair{"dt", dt}, {"a_min", a_min}, {"a_max", a_max}, {"p_bound", p_bound},
                                {"v_bound", v_bound}, {"failure_penalty", failure_penalty}, {"p0", p0}, {"v0", v0}})
    if (!std::isfinite(v)) bad(name, v, "a finite number");
  if (!(dt > 0.0)) bad("dt", dt, "> 0");
  if (substeps < 1 || substeps > 1000000) bad("substeps", substeps, "1 to 1000000");
  if (!(a_min < a_max)) bad("a_min", a_min, "< a_max = " + format_number(a_max));
  if (!(p_bound > 0.0)) bad("p_bound", p_bound, "> 0");
  if (!(v_bound > 0.0)) bad("v_bound", v_bound, "> 0");
  if (!(failure_penalty >= 0.0)) bad("failure_penalty", failure_penalty, ">= 0");
}

DoubleIntegrator::DoubleIntegrator(DoubleIntegratorParameters parameters) : parameters_(parameters) {
  parameters_.validate();
}

VariableRange DoubleIntegrator::state_variable(std::size_t i, const DoubleIntegratorParameters& p) {
  if (i == 0) return {"p", -p.p_bound, p.p_bound, false};
  return {"v", -p.v_bound, p.v_bound, false};
}

VariableRange DoubleIntegrator::action_variable(const DoubleIntegratorParameters& p) {
  return {"a", p.a_min, p.a_max, false};
}

std::unique_ptr<Sensation> DoubleIntegrator::start_trial() {
  x_ = RealVector{parameters_.p0, parameters_.v0};
  return std::make_unique<RealSensation>(x_);
}

double DoubleIntegrator::advance(RealVector& x, double a, bool& out_of_bounds) const {
  const auto& P = parameters_;
  a = std::clamp(a, P.a_min, P.a_max);
  double p = x[0], v = x[1], cost = 0.0;
  out_of_bounds = false;
  for (int i = 0; i < P.substeps; ++i) {
    cost += (p * p + a * a) * P.dt;  // left Riemann sum of the quadratic cost
    v += a * P.dt;                   // velocity first ...
    p += v * P.dt;                   // ... then position with the new velocity
    if (P.check_every_substep && (std::abs(p) > P.p_bound || std::abs(v) > P.v_bound)) {
      out_of_bounds = true;
      break;
    }
  }
  if (std::abs(p) > P.p_bound || std::abs(v) > P.v_bound) out_of_bounds = true;
  x[0] = p;
  x[1] = v;
  return cost;
}

void DoubleIntegrator::step(const Action& action, std::unique_ptr<Sensation>& next_s, double& reward) {
  bool out = false;
  const double cost = advance(x_, real_action(action, 1)[0], out);
  if (out) {
    reward = -(cost + parameters_.failure_penalty);
    next_s.reset();  // TERMINAL_STATE
    return;
  }
  reward = -cost;
  set_real_sensation(next_s, x_);
}

}  // namespace rli
