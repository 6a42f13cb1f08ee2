#define BOOST_TEST_MODULE simulation
#include <boost/test/unit_test.hpp>
#include <string>
#include <vector>

#include "rlinterface/real_vector.h"
#include "rlinterface/simulation.h"

// A scripted environment and agent that record every call, to check the
// Simulation's protocol: call order, trials and steps, the max_steps cut,
// terminal handling and collect_data.
namespace {

std::vector<std::string> calls;

class ScriptedEnvironment final : public rli::Environment {
 public:
  explicit ScriptedEnvironment(int terminal_after) : terminal_after_(terminal_after) {}
  void init(int, char*[]) override { calls.push_back("env.init"); }
  std::unique_ptr<rli::Sensation> start_trial() override {
    calls.push_back("env.start_trial");
    t_ = 0;
    return std::make_unique<rli::RealSensation>(rli::RealVector{0.0});
  }
  void step(const rli::Action& a, std::unique_ptr<rli::Sensation>& next_s, double& reward) override {
    calls.push_back("env.step");
    ++t_;
    reward = rli::real_action(a, 1)[0];
    if (terminal_after_ > 0 && t_ >= terminal_after_) {
      next_s.reset();
    } else {
      if (next_s) ++reused;
      rli::set_real_sensation(next_s, rli::RealVector{double(t_)});
    }
  }
  int reused = 0;

 private:
  int terminal_after_;
  int t_ = 0;
};

class ScriptedAgent final : public rli::Agent {
 public:
  void init(int, char*[]) override { calls.push_back("agent.init"); }
  std::unique_ptr<rli::Action> start_trial(const rli::Sensation& s) override {
    calls.push_back("agent.start_trial");
    last = rli::real_state(s, 1)[0];
    return std::make_unique<rli::RealAction>(rli::RealVector{1.0});
  }
  std::unique_ptr<rli::Action> step(const rli::Sensation* s, double reward) override {
    calls.push_back(s == rli::TERMINAL_STATE ? "agent.step(terminal)" : "agent.step");
    rewards += reward;
    if (s == rli::TERMINAL_STATE) return nullptr;
    BOOST_TEST(rli::real_state(*s, 1)[0] == last + 1.0);  // sees states in order
    last = rli::real_state(*s, 1)[0];
    return std::make_unique<rli::RealAction>(rli::RealVector{1.0});
  }
  double last = 0.0, rewards = 0.0;
};

class RecordingSimulation final : public rli::Simulation {
 public:
  void collect_data(const rli::Sensation& s, const rli::Action&, const rli::Sensation* next_s, double r) override {
    calls.push_back("collect_data");
    ++transitions;
    if (next_s == rli::TERMINAL_STATE) ++terminals;
    else BOOST_TEST(rli::real_state(*next_s, 1)[0] == rli::real_state(s, 1)[0] + 1.0);
    reward += r;
  }
  int transitions = 0, terminals = 0;
  double reward = 0.0;
};

}  // namespace

BOOST_AUTO_TEST_CASE(init_calls_environment_first_and_starts_no_trial) {
  calls.clear();
  ScriptedEnvironment env(0);
  ScriptedAgent agent;
  RecordingSimulation sim;
  sim.init(agent, env);
  BOOST_TEST(calls == (std::vector<std::string>{"env.init", "agent.init"}), boost::test_tools::per_element());
  BOOST_TEST(!sim.in_trial());
}

BOOST_AUTO_TEST_CASE(one_step_has_the_1996_order) {
  calls.clear();
  ScriptedEnvironment env(0);
  ScriptedAgent agent;
  RecordingSimulation sim;
  sim.init(agent, env);
  calls.clear();
  sim.steps(2);
  const std::vector<std::string> expected{"env.start_trial", "agent.start_trial", "env.step", "collect_data",
                                          "agent.step", "env.step", "collect_data", "agent.step"};
  BOOST_TEST(calls == expected, boost::test_tools::per_element());
  BOOST_TEST(sim.total_steps() == 2);  // the automatic start_trial is not a step
  BOOST_TEST(sim.in_trial());
  BOOST_TEST(env.reused == 1);  // the second step reused the first sensation
}

BOOST_AUTO_TEST_CASE(trials_are_cut_at_max_steps_without_telling_the_agent) {
  calls.clear();
  ScriptedEnvironment env(0);  // never terminal
  ScriptedAgent agent;
  RecordingSimulation sim;
  sim.init(agent, env);
  sim.trials(3, 5);
  BOOST_TEST(sim.trial_count() == 3);
  BOOST_TEST(sim.total_steps() == 15);
  BOOST_TEST(sim.transitions == 15);
  BOOST_TEST(sim.terminals == 0);
  BOOST_TEST(std::count(calls.begin(), calls.end(), "agent.step(terminal)") == 0);
  BOOST_TEST(std::count(calls.begin(), calls.end(), "env.start_trial") == 3);
  BOOST_TEST(!sim.in_trial());
}

BOOST_AUTO_TEST_CASE(terminal_state_ends_the_trial_and_the_agent_still_learns) {
  calls.clear();
  ScriptedEnvironment env(3);
  ScriptedAgent agent;
  RecordingSimulation sim;
  sim.init(agent, env);
  sim.trials(2, 100);
  BOOST_TEST(sim.total_steps() == 6);
  BOOST_TEST(sim.terminals == 2);
  BOOST_TEST(std::count(calls.begin(), calls.end(), "agent.step(terminal)") == 2);
  BOOST_TEST(agent.rewards == 6.0);  // the final reward reaches the agent too
  BOOST_TEST(sim.reward == 6.0);
}

BOOST_AUTO_TEST_CASE(steps_start_a_new_trial_after_a_terminal_state) {
  calls.clear();
  ScriptedEnvironment env(2);
  ScriptedAgent agent;
  RecordingSimulation sim;
  sim.init(agent, env);
  sim.steps(5);  // trial 1: 2 steps, trial 2: 2 steps, trial 3: 1 step
  BOOST_TEST(sim.total_steps() == 5);
  BOOST_TEST(sim.trial_count() == 3);
  BOOST_TEST(sim.terminals == 2);
  BOOST_TEST(sim.in_trial());
}

BOOST_AUTO_TEST_CASE(trials_abandon_a_trial_in_progress) {
  calls.clear();
  ScriptedEnvironment env(0);
  ScriptedAgent agent;
  RecordingSimulation sim;
  sim.init(agent, env);
  sim.steps(3);
  sim.trials(1, 2);
  BOOST_TEST(sim.trial_count() == 2);
  BOOST_TEST(sim.trial_steps() == 2);
}

BOOST_AUTO_TEST_CASE(misuse_is_reported) {
  RecordingSimulation sim;
  BOOST_CHECK_THROW(sim.steps(1), std::logic_error);
  ScriptedEnvironment env(0);
  ScriptedAgent agent;
  sim.init(agent, env);
  BOOST_CHECK_THROW(sim.trials(1, 0), std::invalid_argument);
}
