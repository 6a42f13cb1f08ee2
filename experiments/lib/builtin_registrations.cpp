// The paper's environments and agents, registered through the same calls as
// a user's (experiments/lib/registry.h). Their option keys, help texts and
// defaults are the INI keys of experiments/configs/.

#include <stdexcept>
#include <string>
#include <vector>

#include "agents/case_based.h"
#include "agents/cmac.h"
#include "agents/instance_based.h"
#include "agents/lqr_agent.h"
#include "environments/double_integrator.h"
#include "environments/pendulum.h"
#include "experiments/lib/cmac_options.h"
#include "experiments/lib/memory_agents.h"
#include "experiments/lib/registry.h"

namespace rli {

namespace {

void double_integrator_options(OptionGroup& o, DoubleIntegratorParameters& d) {
  o.add("dt", d.dt, "integration step, s (> 0)");
  o.add("substeps", d.substeps, "integration steps per decision step (>= 1)");
  o.add("p0", d.p0, "start position");
  o.add("v0", d.v0, "start velocity");
  o.add("a_min", d.a_min, "lowest acceleration (< a_max)");
  o.add("a_max", d.a_max, "highest acceleration");
  o.add("p_bound", d.p_bound, "fails when |p| > p_bound (> 0)");
  o.add("v_bound", d.v_bound, "fails when |v| > v_bound (> 0)");
  o.add("failure_penalty", d.failure_penalty, "extra cost on leaving the bounds (>= 0)");
  o.add("check_every_substep", d.check_every_substep,
        "check the bounds after every integration step (else once per decision step)");
}

void pendulum_options(OptionGroup& o, PendulumParameters& p) {
  o.add("dt", p.dt, "integration step, s (> 0)");
  o.add("substeps", p.substeps, "integration steps per decision step (>= 1)");
  o.add("theta0", p.theta0, "start angle (0 = upright)", "-pi");
  o.add("omega0", p.omega0, "start angular velocity");
  o.add("alpha_min", p.alpha_min, "lowest angular acceleration");
  o.add("alpha_max", p.alpha_max, "highest angular acceleration");
  o.add("mass", p.mass, "m (> 0)", "1/3");
  o.add("length", p.length, "l (> 0)");
  o.add("gravity", p.gravity, "g (>= 0)");
  o.add("omega_bound", p.omega_bound, "fails when |omega| exceeds this (> 0)", "2pi");
  o.add("signed_bound", p.signed_bound, "true: fail only when omega > omega_bound, as printed in section 5.2");
  o.add("failure_penalty", p.failure_penalty,
        "extra cost on failing (>= 0; the paper names none, the configs use 2000)");
  o.add("check_every_substep", p.check_every_substep, "check the bound after every integration step");
}

std::unique_ptr<LearningAgent> make_lqr(const ComponentSettings&, const AgentSetup& setup) {
  auto lqr = LqrParameters::double_integrator();
  lqr.u_min(0) = setup.space.action().lo;
  lqr.u_max(0) = setup.space.action().hi;
  return std::make_unique<LqrAgent>(lqr);
}

struct NoOptions {};

}  // namespace

void register_builtins() {
  register_environment<DoubleIntegrator, DoubleIntegratorParameters>(
      "double_integrator", "Double integrator, section 5.1 [double_integrator]", double_integrator_options, {},
      {"a_min", "a_max", "p_bound", "v_bound"});
  register_environment<Pendulum, PendulumParameters>(
      "pendulum", "Pendulum swing-up, section 5.2 [pendulum]", pendulum_options, {},
      {"alpha_min", "alpha_max", "omega_bound"});

  register_sarsa_approximator<Cmac, CmacOptions>(
      "cmac", "cmac", "CMAC, section 3.3.2 and Tables 1, 4 [cmac]", add_cmac_options, CmacOptions{},
      cmac_parameters);
  register_sarsa_approximator<InstanceBased, InstanceBasedParameters>(
      "instance_based", "instance", "Instance-based approximator, section 3.3.3 and Table 2 [instance]",
      add_instance_based_options,
      InstanceBasedParameters{}, [](const InstanceBasedParameters& p, const StateActionSpace&) { return p; },
      {"max_cases", "search"});
  register_sarsa_approximator<CaseBased, CaseBasedParameters>(
      "case_based", "case", "Case-based approximator, section 3.3.3 and Tables 3, 5 [case]",
      add_case_based_options,
      CaseBasedParameters{}, [](const CaseBasedParameters& p, const StateActionSpace&) { return p; },
      {"max_cases", "search"});

  ApproximatorType lqr;
  lqr.name = "lqr";
  lqr.section = "lqr";
  lqr.title = "LQR, section 5.1.1 (no options) [lqr]";
  lqr.defaults = [] { return std::make_unique<SettingsOf<NoOptions>>(NoOptions{}, nullptr); };
  lqr.make_agent = make_lqr;
  lqr.learns = false;
  lqr.check_environment = [](const std::string& environment) {
    if (environment != "double_integrator")
      throw std::invalid_argument("approximator = lqr is not accepted; accepted: lqr only with environment = "
                                  "double_integrator");
  };
  register_approximator(std::move(lqr));
}

}  // namespace rli
