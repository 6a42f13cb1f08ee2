#define BOOST_TEST_MODULE memory_agents
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "agents/candidate_actions.h"
#include "environments/double_integrator.h"
#include "experiments/lib/config.h"
#include "experiments/lib/memory_agents.h"
#include "agents/sarsa_agent.h"
#include "rlinterface/simulation.h"

namespace {

struct Parsed {
  rli::InstanceBasedParameters instance;
  rli::CaseBasedParameters case_based;
};

// Parses `args` as a command line, through the experiment layer's
// configuration (an empty INI file, then `args`), into parameter structs.
Parsed parse(std::vector<std::string> args) {
  const auto ini = std::filesystem::temp_directory_path() / ("rli_memory_agents_" + std::to_string(::getpid()) + ".ini");
  std::ofstream(ini) << "";
  struct Remove {
    std::filesystem::path p;
    ~Remove() { std::filesystem::remove(p); }
  } remove{ini};
  const rli::ExperimentConfig c = rli::config_from_file(ini.string(), args);
  return {c.approximator_parameters<rli::InstanceBasedParameters>("instance_based"),
          c.approximator_parameters<rli::CaseBasedParameters>("case_based")};
}

// The double integrator with the non-uniform skewing of Tables 2 and 3.
rli::StateActionSpace space() {
  const auto d = rli::DoubleIntegrator::description_of({});
  return rli::StateActionSpace(d, {/*levels=*/25, rli::ActionPlacement::midpoints},
                               rli::Skewing::roots({3.0, 2.0, 2.0}, d.variables()));
}

}  // namespace

BOOST_AUTO_TEST_CASE(defaults_are_the_papers) {
  const Parsed p = parse({});
  BOOST_TEST(p.instance.tau_d == 0.06);
  BOOST_TEST(p.instance.tau_k == 0.06);
  // The configs' reading (Table 2's kernel, squared thresholds, range-normalised distances) ...
  BOOST_TEST((p.instance.kernel == rli::KernelForm::exp_d2_tau));
  BOOST_TEST((p.instance.threshold == rli::ThresholdMode::squared));
  BOOST_TEST((p.instance.scaling == rli::DistanceScaling::range));
  BOOST_TEST((p.case_based.kernel == rli::KernelForm::exp_d2_tau));
  BOOST_TEST((p.case_based.threshold == rli::ThresholdMode::squared));
  // ... and the text's literal reading as a preset.
  const auto text = rli::InstanceBasedParameters::paper_text();
  BOOST_TEST((text.kernel == rli::KernelForm::exp_d2_tau2));
  BOOST_TEST((text.threshold == rli::ThresholdMode::distance));
  BOOST_TEST((text.scaling == rli::DistanceScaling::raw));
  BOOST_TEST(!text.wrap_periodic);
  const auto case_text = rli::CaseBasedParameters::paper_text();
  BOOST_TEST((case_text.kernel == rli::KernelForm::exp_d2_tau2));
  BOOST_TEST((case_text.threshold == rli::ThresholdMode::distance));
  BOOST_TEST(case_text.tau_kx == p.case_based.tau_kx);
  BOOST_TEST(p.case_based.tau_d == 0.075);
  BOOST_TEST(p.case_based.tau_kx == 0.085);
  BOOST_TEST(p.case_based.tau_ku == 0.2);
  BOOST_TEST(p.case_based.rho == 0.6);
  BOOST_TEST(p.case_based.actions == 6);
  BOOST_TEST((p.case_based.metric == std::vector<double>{1.0, 1.0, -1.75, 1.75}));
  BOOST_TEST((p.case_based.action_trace == rli::ActionTrace::printed));
}

BOOST_AUTO_TEST_CASE(options_set_the_fields) {
  const Parsed p = parse({"--instance.tau_d=0.05", "--instance.kernel=exp_d2_tau2", "--instance.threshold=distance",
                          "--instance.scaling=raw", "--instance.wrap_periodic=false",
                          "--instance.initial_value=estimate", "--instance.addition=after", "--instance.max_cases=7",
                          "--instance.search=brute", "--case.tau_kx=0.05", "--case.metric=identity",
                          "--case.action_trace=gradient", "--case.action_placement=midpoints",
                          "--case.action_spacing=raw", "--case.actions=4", "--case.rho=0.25"});
  BOOST_TEST(p.instance.tau_d == 0.05);
  BOOST_TEST((p.instance.kernel == rli::KernelForm::exp_d2_tau2));  // each differs from the default
  BOOST_TEST((p.instance.threshold == rli::ThresholdMode::distance));
  BOOST_TEST((p.instance.scaling == rli::DistanceScaling::raw));
  BOOST_TEST(!p.instance.wrap_periodic);
  BOOST_TEST((p.instance.initial_value == rli::NewCaseValue::estimate));
  BOOST_TEST((p.instance.addition == rli::CaseAddition::after));
  BOOST_TEST(p.instance.max_cases == 7u);
  BOOST_TEST((p.instance.search == rli::NeighbourSearch::brute));
  BOOST_TEST(p.case_based.tau_kx == 0.05);
  BOOST_TEST(p.case_based.metric.empty());
  BOOST_TEST((p.case_based.action_trace == rli::ActionTrace::gradient));
  BOOST_TEST((p.case_based.action_placement == rli::ActionPlacement::midpoints));
  BOOST_TEST((p.case_based.action_spacing == rli::ActionSpacing::raw));
  BOOST_TEST(p.case_based.actions == 4);
  BOOST_TEST(p.case_based.rho == 0.25);
  BOOST_TEST((parse({"--case.metric=2,0,0,0.5"}).case_based.metric == std::vector<double>{2.0, 0.0, 0.0, 0.5}));
}

BOOST_AUTO_TEST_CASE(bad_values_name_the_option) {
  auto message = [](std::vector<std::string> args) -> std::string {
    try {
      parse(std::move(args));
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  BOOST_TEST(message({"--instance.kernel=gauss"}).find("instance.kernel") != std::string::npos);
  BOOST_TEST(message({"--case.threshold=sq"}).find("case.threshold") != std::string::npos);
  BOOST_TEST(message({"--instance.search=kdtree"}).find("instance.search") != std::string::npos);
  BOOST_TEST(message({"--case.action_trace=as_printed"}).find("case.action_trace") != std::string::npos);
  BOOST_TEST(message({"--case.action_spacing=uniform"}).find("case.action_spacing") != std::string::npos);
  BOOST_TEST(message({"--instance.tau_k=0"}).find("instance.tau_k") != std::string::npos);
  BOOST_TEST(message({"--case.rho=1.5"}).find("case.rho") != std::string::npos);
  BOOST_TEST(message({"--case.actions=0"}).find("case.actions") != std::string::npos);
  BOOST_TEST(message({"--case.metric=1,x"}).find("case.metric") != std::string::npos);
  BOOST_TEST(message({"--instance.max_cases=0"}).find("instance.max_cases") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(agents_are_built_and_run) {
  // Both agents with their default (the configs') parameters and Tables 2
  // and 3's SARSA constants, on the skewed double integrator: the memory
  // holds at most one case per visited step, every case lies in the skewed
  // space, and 30 trials bring the cost down from the first trial's.
  class CostSim final : public rli::Simulation {
   public:
    void collect_data(const rli::Sensation&, const rli::Action&, const rli::Sensation*, double r) override {
      cost -= r;
    }
    double cost = 0.0;
  };
  const auto sp = space();
  for (int which = 0; which < 2; ++which) {
    BOOST_TEST_CONTEXT((which == 0 ? "instance-based" : "case-based")) {
      rli::SarsaParameters sarsa;
      sarsa.alpha = which == 0 ? 0.5 : 0.4;
      sarsa.lambda = which == 0 ? 0.8 : 0.7;
      std::unique_ptr<rli::LearningAgent> agent;
      std::function<const double*(std::size_t)> case_point;
      std::size_t dims = 0;
      if (which == 0) {
        auto a = std::make_unique<rli::SarsaAgent<rli::InstanceBased>>(sarsa, sp, rli::InstanceBasedParameters{},
                                                                       rli::Random(1, 2));
        case_point = [p = a.get()](std::size_t i) { return p->approximator().case_coordinates(i); };
        dims = 3;
        agent = std::move(a);
      } else {
        auto a = std::make_unique<rli::SarsaAgent<rli::CaseBased>>(sarsa, sp, rli::CaseBasedParameters{},
                                                                   rli::Random(1, 2));
        case_point = [p = a.get()](std::size_t i) { return p->approximator().case_coordinates(i); };
        dims = 2;
        agent = std::move(a);
      }
      rli::DoubleIntegrator env;
      CostSim sim;
      sim.init(*agent, env);
      std::vector<double> cost;
      for (int t = 0; t < 30; ++t) {
        sim.cost = 0.0;
        sim.trials(1, 200);
        cost.push_back(sim.cost);
      }
      BOOST_TEST(agent->num_cases() > 0u);
      BOOST_TEST(agent->num_cases() <= static_cast<std::size_t>(sim.total_steps()));
      BOOST_TEST(agent->cases_refused() == 0u);
      BOOST_TEST(!agent->memory_full());
      // Range-normalised coordinates of the skewed double integrator: [-1, 1] on each variable.
      for (std::size_t i = 0; i < agent->num_cases(); ++i)
        for (std::size_t k = 0; k < dims; ++k) BOOST_TEST_REQUIRE(std::abs(case_point(i)[k]) <= 1.0 + 1e-12);
      const double last = (cost[27] + cost[28] + cost[29]) / 3.0;
      BOOST_TEST(last < cost[0] / 2.0, "trial 1 " << cost[0] << ", trials 28-30 " << last);
    }
  }
  // A bounded memory reports its refusals.
  rli::InstanceBasedParameters small;
  small.max_cases = 2;
  rli::SarsaAgent<rli::InstanceBased> agent(rli::SarsaParameters{}, sp, small, rli::Random(1, 2));
  rli::DoubleIntegrator env;
  rli::Simulation sim;
  sim.init(agent, env);
  sim.trials(3, 200);
  BOOST_TEST(agent.num_cases() == 2u);
  BOOST_TEST(agent.memory_full());
  BOOST_TEST(agent.cases_refused() > 0u);
}
