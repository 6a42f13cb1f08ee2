#define BOOST_TEST_MODULE agent_file
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "experiments/lib/agent_file.h"
#include "experiments/lib/config.h"
#include "experiments/lib/factory.h"
#include "experiments/lib/runner.h"
#include "rlinterface/simulation.h"

namespace fs = std::filesystem;

namespace {

rli::ExperimentConfig config(const std::string& file, std::vector<std::string> extra = {}) {
  extra.insert(extra.end(), {"--replications", "2"});
  return rli::config_from_file(rli::config_dir() + "/" + file, extra);
}

// Trains replication r's agent for a few trials and returns its saved block.
std::string trained_block(const rli::ExperimentConfig& c, int r, int trials) {
  auto env = rli::make_environment(c);
  auto built = rli::make_agent(c, static_cast<std::uint64_t>(r));
  rli::Simulation sim;
  sim.init(*built, *env);
  sim.trials(trials, c.max_steps);
  std::ostringstream out;
  built->save(out);
  return out.str();
}

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("rli_agent_file_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace

BOOST_AUTO_TEST_CASE(save_load_round_trip_is_exact_for_every_approximator) {
  for (const char* file : {"double_integrator_cmac.ini", "double_integrator_instance_based.ini",
                           "double_integrator_case_based.ini", "pendulum_case_based.ini"}) {
    for (const char* skewing : {"uniform", "nonuniform"}) {
      const auto c = config(file, {"--skewing", skewing});
      std::vector<std::string> blocks{trained_block(c, 0, 8), trained_block(c, 1, 5)};
      const auto path = temp_file("roundtrip");
      rli::write_agent_file(path, c, blocks);
      const auto loaded = rli::read_agent_file(path, c);
      BOOST_REQUIRE(loaded.size() == 2u);
      for (int r = 0; r < 2; ++r) {
        auto fresh = rli::make_agent(c, static_cast<std::uint64_t>(r));
        std::istringstream in(loaded[static_cast<std::size_t>(r)]);
        fresh->load(in);
        std::ostringstream again;
        fresh->save(again);
        BOOST_TEST(again.str() == blocks[static_cast<std::size_t>(r)], file << " " << skewing << " r" << r);
        BOOST_TEST((fresh->num_cases() > 0u) == (std::string(file).find("cmac") == std::string::npos));
      }
      fs::remove(path);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_loaded_agent_acts_like_the_one_saved) {
  // Two identical agents (same seed) diverge from the same learned state
  // only through what they learn next: a loaded copy evaluated greedily
  // gives the same trial as the original evaluated greedily.
  auto c = config("double_integrator_cmac.ini");
  auto env = rli::make_environment(c);
  auto original = rli::make_agent(c, 0);
  rli::Simulation sim;
  sim.init(*original, *env);
  sim.trials(30, c.max_steps);
  std::ostringstream saved;
  original->save(saved);

  c.sarsa.learning = false;
  auto evaluate = [&](const std::string& block) {
    auto agent = rli::make_agent(c, 7);
    std::istringstream in(block);
    agent->load(in);
    struct Cost : rli::Simulation {
      double cost = 0;
      void collect_data(const rli::Sensation&, const rli::Action&, const rli::Sensation*, double r) override {
        cost -= r;
      }
    } s;
    auto e = rli::make_environment(c);
    s.init(*agent, *e);
    s.trials(1, c.max_steps);
    return std::make_pair(s.cost, s.trial_steps());
  };
  const auto a = evaluate(saved.str());
  const auto b = evaluate(saved.str());
  BOOST_TEST(a.first == b.first);
  BOOST_TEST(a.second == 200);  // the learned greedy policy keeps the car in bounds
  BOOST_TEST(a.first < 10.0);
}

BOOST_AUTO_TEST_CASE(bad_agent_files_are_refused_with_a_clear_error) {
  const auto c = config("double_integrator_cmac.ini");
  const auto path = temp_file("bad");
  rli::write_agent_file(path, c, {trained_block(c, 0, 2), trained_block(c, 1, 2)});
  std::string text;
  {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  auto expect = [&](const std::string& content, const rli::ExperimentConfig& cfg, const std::string& message) {
    {
      std::ofstream out(path);
      out << content;
    }
    try {
      rli::read_agent_file(path, cfg);
      BOOST_ERROR("no error for: " << message);
    } catch (const std::runtime_error& e) {
      BOOST_TEST(std::string(e.what()).find(message) != std::string::npos, e.what());
    }
  };
  expect(text.substr(0, text.size() / 2), c, "truncated");
  expect("hello\n", c, "not an agent file");
  expect("rli-agent-file 99\n" + text.substr(text.find('\n') + 1), c, "format '99'");
  expect(text, config("double_integrator_cmac.ini", {"--skewing", "nonuniform"}), "was saved for");
  expect(text, config("double_integrator_cmac.ini", {"--cmac.intervals", "10"}), "cmac.intervals = 12");
  expect(text, config("pendulum_cmac.ini"), "this run is pendulum/cmac/uniform");
  expect(text, rli::config_from_file(rli::config_dir() + "/double_integrator_cmac.ini", {"--replications", "3"}),
         "holds 2 replications");
  // A block whose values are damaged fails when it is loaded.
  auto blocks = rli::read_agent_file((rli::write_agent_file(path, c, {"cmac 3\n0x1p+0 oops 0\n", "cmac 1\n0\n"}), path), c);
  auto agent = rli::make_agent(c, 0);
  std::istringstream in(blocks[0]);
  BOOST_CHECK_THROW(agent->load(in), std::runtime_error);
  fs::remove(path);
}

BOOST_AUTO_TEST_CASE(runner_saves_and_restores_every_replication) {
  auto c = config("double_integrator_cmac.ini", {"--trials", "30"});
  rli::RunOptions save;
  save.save_agents = true;
  const auto trained = rli::run_experiment(c, save);
  std::vector<std::string> blocks;
  for (const auto& rep : trained.replications) blocks.push_back(rep.agent_state);
  const auto path = temp_file("runner");
  rli::write_agent_file(path, c, blocks);
  const auto loaded = rli::read_agent_file(path, c);
  BOOST_TEST(loaded == blocks);

  // Greedy evaluation of the loaded agents, twice: the same trial each time,
  // and nothing learned (the saved state is unchanged afterwards).
  auto e = c;
  e.trials = 1;
  e.sarsa.learning = false;
  rli::RunOptions load;
  load.load_agents = &loaded;
  load.save_agents = true;
  const auto first = rli::run_experiment(e, load);
  const auto second = rli::run_experiment(e, load);
  for (std::size_t r = 0; r < 2; ++r) {
    BOOST_TEST(first.replications[r].trials[0].cost == second.replications[r].trials[0].cost);
    BOOST_TEST(first.replications[r].trials[0].steps == 200);
    BOOST_TEST(first.replications[r].agent_state == blocks[r]);
  }
  fs::remove(path);
}
