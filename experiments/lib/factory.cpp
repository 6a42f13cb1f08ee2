#include "lib/factory.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "agents/candidate_actions.h"
#include "agents/cmac.h"
#include "agents/lqr_agent.h"
#include "lib/cli.h"

namespace rli {

std::vector<VariableRange> environment_variables(const ExperimentConfig& c) {
  if (c.environment == "pendulum")
    return {Pendulum::state_variable(0, c.pendulum), Pendulum::state_variable(1, c.pendulum),
            Pendulum::action_variable(c.pendulum)};
  return {DoubleIntegrator::state_variable(0, c.double_integrator),
          DoubleIntegrator::state_variable(1, c.double_integrator),
          DoubleIntegrator::action_variable(c.double_integrator)};
}

std::unique_ptr<Environment> make_environment(const ExperimentConfig& c) {
  if (c.environment == "pendulum") return std::make_unique<Pendulum>(c.pendulum);
  return std::make_unique<DoubleIntegrator>(c.double_integrator);
}

namespace {

std::vector<double> parse_exponents(const std::string& text, std::size_t n) {
  std::vector<double> k;
  std::string item;
  const bool ok = cli::parse_number_list(text, k, item);
  if (ok)  // every item is a number: name the first one that is not > 0, as written
    for (std::size_t i = 0, start = 0; i < k.size(); ++i) {
      const std::size_t end = std::min(text.find(',', start), text.size());
      if (!(k[i] > 0.0)) {
        item = text.substr(start, end - start);
        break;
      }
      start = end + 1;
    }
  if (!ok || !item.empty())
    throw cli::UsageError("skew_exponents: '" + item + "' is not accepted; accepted: numbers > 0, comma-separated");
  if (k.size() != n)
    throw cli::UsageError("skew_exponents = " + text + " needs " + std::to_string(n) +
                          " values (one per state variable and the action)");
  return k;
}

}  // namespace

AgentContext make_agent_context(const ExperimentConfig& c, std::uint64_t replication) {
  AgentContext ctx;
  ctx.sarsa = c.sarsa;
  ctx.ranges = environment_variables(c);
  ctx.state_size = ctx.ranges.size() - 1;
  const VariableRange& action = ctx.ranges.back();
  ctx.action_min = action.lo;
  ctx.action_max = action.hi;
  ctx.candidates = candidate_actions(c.action_levels, action.lo, action.hi, parse_action_placement(c.action_placement));
  if (c.skewing == "nonuniform") {
    const auto k = parse_exponents(c.skew_exponents, ctx.ranges.size());
    const auto norm = c.skew_normalisation == "raw" ? SkewingFunction::Normalisation::raw
                                                    : SkewingFunction::Normalisation::range;
    std::vector<SkewingFunction> f;
    for (std::size_t i = 0; i < k.size(); ++i) f.push_back(SkewingFunction::root(k[i], ctx.ranges[i], norm));
    ctx.skewing = Skewing(std::move(f));
  } else {
    ctx.skewing = Skewing::uniform(ctx.ranges.size());
  }
  ctx.random = Random(c.seed, replication);
  return ctx;
}

CmacParameters make_cmac_parameters(const ExperimentConfig& c) {
  const auto vars = environment_variables(c);
  std::vector<std::string> names;
  for (const auto& v : vars) names.push_back(v.name);
  std::string spec = c.cmac_tilings;
  if (spec.empty()) {  // Table 1 / Table 4
    const std::string x1 = names[0], x2 = names[1], u = names[2];
    spec = "12:" + x1 + "," + x2 + "," + u + ";12:" + x1 + "," + x2 + ";6:" + x1 + ";6:" + x2;
  }
  CmacParameters p;
  try {
    p.groups = parse_tiling_groups(spec, names, c.cmac_intervals);
    p.offsets = parse_tile_offsets(c.cmac_offsets);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
  p.memory_size = c.cmac_memory_size;
  p.wrap_periodic = c.cmac_wrap_periodic;
  return p;
}

BuiltAgent make_agent(const ExperimentConfig& c, std::uint64_t replication) {
  if (c.approximator == "lqr") {
    auto lqr = LqrParameters::double_integrator();
    lqr.u_min(0) = c.double_integrator.a_min;
    lqr.u_max(0) = c.double_integrator.a_max;
    return {std::make_unique<LqrAgent>(lqr), [] { return std::size_t{0}; }, {}, {}};  // nothing to save
  }
  AgentContext ctx = make_agent_context(c, replication);
  if (c.approximator == "cmac") {
    Cmac cmac(make_cmac_parameters(c), ctx.skewed_ranges(), ctx.state_size, ctx.skewed_candidates());
    return make_sarsa_agent(ctx, std::move(cmac));
  }
  if (c.approximator == "instance_based") return make_instance_based_agent(ctx, c.instance);
  if (c.approximator == "case_based") return make_case_based_agent(ctx, c.case_based);
  throw cli::UsageError("approximator = " + c.approximator + " is not available");
}

}  // namespace rli
