#define BOOST_TEST_MODULE conformance
#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <string_view>

#include "environments/double_integrator.h"
#include "environments/pendulum.h"
#include "rlinterface/random.h"
#include "rlinterface/real_vector.h"
#include "rlinterface/testing/conformance.h"
#include "rlinterface/time_limit.h"

// The conformance suite on the project's environments and on small agents,
// and on one deliberately broken environment or agent per contract: each
// must be caught, and for the reason it is named for.
namespace {

namespace ct = rli::testing;
namespace k = rli::testing::contract;
using rli::RealVector;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// `check` must throw a ConformanceError for `expected`, and say so in what().
template <class Check>
ct::ConformanceError require_violation(Check check, std::string_view expected) {
  BOOST_CHECK_THROW(check(), ct::ConformanceError);
  try {
    check();
  } catch (const ct::ConformanceError& e) {
    BOOST_TEST(e.contract() == std::string(expected), "caught for another contract: " << e.what());
    BOOST_TEST(std::string_view(e.what()).find(expected) != std::string_view::npos, e.what());
    BOOST_TEST_MESSAGE(e.what());
    return e;
  }
  BOOST_ERROR("no ConformanceError; expected \"" << expected << "\"");
  return ct::ConformanceError("none", -1, -1, "");
}

// Some other sensation and action type.
class OtherSensation final : public rli::Sensation {};
class OtherAction final : public rli::Action {};

// ------------------------------------------------------------ environments

enum class Flaw {
  none,
  refuses_outside,             // correct: refuses out-of-range actions with std::invalid_argument
  out_of_range,                // a sensation beyond its described range
  unwrapped_periodic,          // a periodic variable reported one turn on, not wrapped
  nan_reward,
  no_reward_at_terminal,       // forgets to write the reward on the terminal step
  description_changes,         // mid-trial
  invalid_description,         // a variable without a name
  global_counter,              // instances share a counter: not deterministic
  unseeded,                    // noise from std::random_device
  mutates_caller_sensation,    // keeps a pointer to the sensation it returned and writes into it
  returns_caller_sensation,    // hands the caller's sensation back as next_s
  ignores_reused_next_s,       // leaves next_s as it came when it arrives non-null
  wrong_size,
  not_real,                    // not a RealSensation, though described
  null_start,
  throws_mid_trial,
  start_fails_after_terminal,
  no_clip,                     // applies out-of-range actions as they are
  throws_runtime_error_outside,
  nan_outside,
  refuses_range_end,           // treats the range ends as outside
};

int global_counter = 0;

// x in [-1, 1], action u in [-1, 1] (clipped), x' = (x + u) / 2, reward -x'^2.
// Trials 1, 4, 7, ... (from 0) end with TERMINAL_STATE after 10 steps; the others go
// on until the harness ends them.
class Toy final : public rli::DescribedEnvironment {
 public:
  explicit Toy(Flaw flaw = Flaw::none) : flaw_(flaw) {}

  rli::EnvironmentDescription description() const override {
    rli::EnvironmentDescription d{{{"x", -1.0, 1.0, false}}, {{"u", -1.0, 1.0, false}}};
    if (flaw_ == Flaw::description_changes) d.state[0].hi = 1.0 + double(steps_);
    if (flaw_ == Flaw::invalid_description) d.state[0].name.clear();
    if (flaw_ == Flaw::unwrapped_periodic) d.state[0].periodic = true;
    return d;
  }

  std::unique_ptr<rli::Sensation> start_trial() override {
    if (flaw_ == Flaw::start_fails_after_terminal && ended_) throw std::logic_error("Toy: the trial has ended");
    ++trial_;
    steps_ = 0;
    x_ = flaw_ == Flaw::global_counter ? 0.01 * (global_counter++ % 50) : 0.0;
    if (flaw_ == Flaw::null_start) return nullptr;
    auto s = std::make_unique<rli::RealSensation>(RealVector{x_});
    last_ = s.get();
    return s;
  }

  void step(const rli::Action& a, std::unique_ptr<rli::Sensation>& next_s, double& reward) override {
    double u = rli::real_action(a, 1)[0];
    const bool outside = u < -1.0 || u > 1.0;
    if (outside && flaw_ == Flaw::refuses_outside) throw std::invalid_argument("Toy: u outside [-1, 1]");
    if (outside && flaw_ == Flaw::throws_runtime_error_outside) throw std::runtime_error("Toy: bad u");
    if (outside && flaw_ == Flaw::nan_outside) u = std::sqrt(1.0 - u * u);
    if (flaw_ == Flaw::refuses_range_end && (u <= -1.0 || u >= 1.0))
      throw std::invalid_argument("Toy: u must be inside (-1, 1)");
    if (flaw_ != Flaw::no_clip && flaw_ != Flaw::nan_outside) u = std::clamp(u, -1.0, 1.0);
    x_ = 0.5 * (x_ + u);
    ++steps_;
    if (flaw_ == Flaw::throws_mid_trial && steps_ == 7) throw std::runtime_error("Toy: out of memory");
    const bool terminal = trial_ % 3 == 1 && steps_ == 10;
    if (!(terminal && flaw_ == Flaw::no_reward_at_terminal)) reward = -x_ * x_;
    if (flaw_ == Flaw::nan_reward && steps_ == 4) reward = kNaN;
    if (flaw_ == Flaw::unseeded) reward += 1e-3 * std::uniform_real_distribution<double>()(device_);
    if (terminal) {
      ended_ = true;
      next_s.reset();  // TERMINAL_STATE
      return;
    }
    double shown = x_;
    if (flaw_ == Flaw::out_of_range && steps_ == 3) shown = 1.5;
    if (flaw_ == Flaw::unwrapped_periodic && steps_ == 3) shown = x_ + 2.0;
    write(next_s, shown);
  }

 private:
  void write(std::unique_ptr<rli::Sensation>& next_s, double shown) {
    switch (flaw_) {
      case Flaw::wrong_size:
        rli::set_real_sensation(next_s, RealVector{shown, 0.0});
        return;
      case Flaw::not_real:
        next_s = std::make_unique<OtherSensation>();
        return;
      case Flaw::mutates_caller_sensation:
        last_->x = RealVector{shown};  // the caller's current sensation
        next_s = std::make_unique<rli::RealSensation>(RealVector{shown});
        last_ = static_cast<rli::RealSensation*>(next_s.get());
        return;
      case Flaw::returns_caller_sensation:
        next_s.reset(last_);
        last_->x = RealVector{shown};
        return;
      case Flaw::ignores_reused_next_s:
        if (!next_s) next_s = std::make_unique<rli::RealSensation>(RealVector{shown});
        return;
      default:
        rli::set_real_sensation(next_s, RealVector{shown});
    }
  }

  Flaw flaw_;
  double x_ = 0.0;
  int trial_ = -1;
  std::int64_t steps_ = 0;
  bool ended_ = false;
  rli::RealSensation* last_ = nullptr;  // only the flawed cases use it
  std::random_device device_;
};

ct::EnvironmentFactory toy(Flaw flaw = Flaw::none) {
  return [flaw] { return std::make_unique<Toy>(flaw); };
}

// A TimeLimit that owns its inner environment, so a factory can make one.
class TimedDoubleIntegrator final : public rli::DescribedEnvironment {
 public:
  std::unique_ptr<rli::Sensation> start_trial() override { return limit_.start_trial(); }
  void step(const rli::Action& a, std::unique_ptr<rli::Sensation>& next_s, double& reward) override {
    limit_.step(a, next_s, reward);
  }
  rli::EnvironmentDescription description() const override { return limit_.description(); }

 private:
  rli::DoubleIntegrator inner_;
  rli::TimeLimit limit_{inner_, 30};
};

// The random walk of doc/examples/random_walk_example.cpp (not reusable
// from there: it lives beside main): states 1..5, actions -1/+1, no
// description.
class RandomWalk final : public rli::Environment {
 public:
  std::unique_ptr<rli::Sensation> start_trial() override {
    position_ = 3;
    return std::make_unique<rli::RealSensation>(RealVector{double(position_)});
  }
  void step(const rli::Action& a, std::unique_ptr<rli::Sensation>& next_s, double& reward) override {
    position_ += rli::real_action(a, 1)[0] > 0.0 ? 1 : -1;
    reward = position_ == 6 ? 1.0 : 0.0;
    if (position_ == 0 || position_ == 6) {
      next_s.reset();
    } else {
      rli::set_real_sensation(next_s, RealVector{double(position_)});
    }
  }

 private:
  int position_ = 3;
};

std::unique_ptr<rli::Action> plus_or_minus_one(rli::Random& random) {
  return std::make_unique<rli::RealAction>(RealVector{random.below(2) ? 1.0 : -1.0});
}

// ------------------------------------------------------------ agents

enum class AgentFlaw {
  none,
  null_on_step,
  null_on_start,
  throws_on_terminal,
  keeps_pointer,          // keeps the sensation's address instead of a copy
  out_of_range,
  wrong_size,
  nan_action,
  not_real,
  global_counter,
  unseeded,
  needs_terminal,         // refuses a new trial unless the last one ended with TERMINAL_STATE
  wrong_state_size,       // expects sensations of 2 values
};

int agent_counter = 0;

// Acts uniformly in [lo, hi], nudged by the previous sensation's first
// value, so what it keeps of a sensation matters.
class ToyAgent final : public rli::Agent {
 public:
  ToyAgent(std::uint64_t seed, double lo, double hi, std::size_t state_size, AgentFlaw flaw)
      : random_(seed), lo_(lo), hi_(hi), state_size_(state_size), flaw_(flaw) {
    if (flaw_ == AgentFlaw::unseeded) random_.reseed(std::random_device()());
  }

  std::unique_ptr<rli::Action> start_trial(const rli::Sensation& s) override {
    if (flaw_ == AgentFlaw::needs_terminal && in_trial_) throw std::logic_error("ToyAgent: trial in progress");
    in_trial_ = true;
    steps_ = 0;
    remember(s);
    if (flaw_ == AgentFlaw::null_on_start) return nullptr;
    return act(0.0);
  }

  std::unique_ptr<rli::Action> step(const rli::Sensation* next_s, double) override {
    if (next_s == rli::TERMINAL_STATE) {
      if (flaw_ == AgentFlaw::throws_on_terminal) throw std::logic_error("ToyAgent: no sensation");
      in_trial_ = false;
      return nullptr;  // ignored
    }
    ++steps_;
    const double previous = flaw_ == AgentFlaw::keeps_pointer ? kept_->x[0] : last_[0];
    remember(*next_s);
    if (flaw_ == AgentFlaw::null_on_step && steps_ == 5) return nullptr;
    return act(previous);
  }

 private:
  void remember(const rli::Sensation& s) {
    last_ = rli::real_state(s, flaw_ == AgentFlaw::wrong_state_size ? state_size_ + 1 : state_size_);
    kept_ = dynamic_cast<const rli::RealSensation*>(&s);
  }

  std::unique_ptr<rli::Action> act(double previous) {
    double u = std::clamp(random_.uniform(lo_, hi_) + 0.1 * previous, lo_, hi_);
    if (flaw_ == AgentFlaw::global_counter) u = std::clamp(u + 1e-3 * (agent_counter++ % 7), lo_, hi_);
    if (flaw_ == AgentFlaw::out_of_range && steps_ == 3) u = hi_ + 0.5;
    if (flaw_ == AgentFlaw::nan_action && steps_ == 3) u = kNaN;
    if (flaw_ == AgentFlaw::not_real) return std::make_unique<OtherAction>();
    if (flaw_ == AgentFlaw::wrong_size) return std::make_unique<rli::RealAction>(RealVector{u, u});
    return std::make_unique<rli::RealAction>(RealVector{u});
  }

  rli::Random random_;
  double lo_, hi_;
  std::size_t state_size_;
  AgentFlaw flaw_;
  RealVector last_;
  const rli::RealSensation* kept_ = nullptr;  // only keeps_pointer reads it
  bool in_trial_ = false;
  std::int64_t steps_ = 0;
};

ct::AgentFactory toy_agent(AgentFlaw flaw = AgentFlaw::none, double lo = -1.0, double hi = 1.0,
                           std::size_t state_size = 1) {
  return [=](std::uint64_t seed) { return std::make_unique<ToyAgent>(seed, lo, hi, state_size, flaw); };
}

// The random agent of the random-walk example: -1 or +1 at random.
class RandomWalkAgent final : public rli::Agent {
 public:
  explicit RandomWalkAgent(std::uint64_t seed) : random_(seed) {}
  std::unique_ptr<rli::Action> start_trial(const rli::Sensation&) override { return plus_or_minus_one(random_); }
  std::unique_ptr<rli::Action> step(const rli::Sensation* next_s, double) override {
    if (next_s == rli::TERMINAL_STATE) return nullptr;
    return plus_or_minus_one(random_);
  }

 private:
  rli::Random random_;
};

}  // namespace

// ------------------------------------------------------------ passing environments

BOOST_AUTO_TEST_CASE(double_integrator_conforms) {
  const auto report = ct::check_environment([] { return std::make_unique<rli::DoubleIntegrator>(); });
  BOOST_TEST_MESSAGE(report.summary());
  BOOST_TEST(report.skipped.empty());
  BOOST_TEST(report.was_checked(k::kEdgeActions));
  BOOST_TEST(report.was_checked(k::kSensationInRange));
  BOOST_TEST(report.terminal_trials > 0);  // random actions soon leave the bounds
}

BOOST_AUTO_TEST_CASE(pendulum_conforms) {
  const auto report = ct::check_environment([] { return std::make_unique<rli::Pendulum>(); });
  BOOST_TEST_MESSAGE(report.summary());
  BOOST_TEST(report.skipped.empty());
  BOOST_TEST(report.cut_trials > 0);
  rli::PendulumParameters p;  // a trial that fails early, and wraps the angle often
  p.theta0 = 0.0;
  p.omega_bound = 3.0;
  p.failure_penalty = 10.0;
  const auto failing = ct::check_environment([p] { return std::make_unique<rli::Pendulum>(p); });
  BOOST_TEST(failing.terminal_trials > 0);
}

BOOST_AUTO_TEST_CASE(time_limit_conforms) {
  const auto report = ct::check_environment([] { return std::make_unique<TimedDoubleIntegrator>(); });
  BOOST_TEST(report.terminal_trials == 5);
}

BOOST_AUTO_TEST_CASE(toy_conforms_and_refusing_outside_actions_is_allowed) {
  const auto report = ct::check_environment(toy());
  BOOST_TEST(report.terminal_trials == 2);  // trials 1 and 4 of 0..4
  BOOST_TEST(report.cut_trials == 3);
  ct::check_environment(toy(Flaw::refuses_outside));
}

BOOST_AUTO_TEST_CASE(an_undescribed_environment_needs_a_sampler) {
  auto walk = [] { return std::make_unique<RandomWalk>(); };
  BOOST_CHECK_THROW(ct::check_environment(walk), std::invalid_argument);
  const auto report = ct::check_environment(walk, {}, plus_or_minus_one);
  BOOST_TEST_MESSAGE(report.summary());
  BOOST_TEST(!report.was_checked(k::kSensationInRange));
  BOOST_TEST(report.was_checked(k::kSensationReuse));
  BOOST_TEST(report.terminal_trials == 5);
}

BOOST_AUTO_TEST_CASE(misuse_is_an_invalid_argument_naming_the_option) {
  auto message = [](const ct::ConformanceOptions& o) {
    try {
      ct::check_environment(toy(), o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ct::ConformanceOptions o;
  o.trials = 0;
  BOOST_TEST(message(o).find("trials") != std::string::npos);
  o = {};
  o.max_steps = 0;
  BOOST_TEST(message(o).find("max_steps") != std::string::npos);
  o = {};
  o.range_tolerance = -1.0;
  BOOST_TEST(message(o).find("range_tolerance") != std::string::npos);
  o.range_tolerance = kNaN;
  BOOST_TEST(message(o).find("range_tolerance") != std::string::npos);
  BOOST_CHECK_THROW(ct::check_environment(ct::EnvironmentFactory{}), std::invalid_argument);
  BOOST_CHECK_THROW(ct::check_environment([] { return std::unique_ptr<rli::Environment>(); }), std::invalid_argument);
  BOOST_CHECK_THROW(ct::check_agent(ct::AgentFactory{}, toy()), std::invalid_argument);
  BOOST_CHECK_THROW(ct::check_agent([](std::uint64_t) { return std::unique_ptr<rli::Agent>(); }, toy()),
                    std::invalid_argument);
}

// ------------------------------------------------------------ broken environments

BOOST_AUTO_TEST_CASE(sensation_out_of_range_is_caught_where_it_happens) {
  const auto e = require_violation([] { ct::check_environment(toy(Flaw::out_of_range)); }, k::kSensationInRange);
  BOOST_TEST(e.trial() == 0);
  BOOST_TEST(e.step() == 3);
  ct::ConformanceOptions lenient;
  lenient.check_ranges = false;
  const auto report = ct::check_environment(toy(Flaw::out_of_range), lenient);
  BOOST_TEST(!report.was_checked(k::kSensationInRange));
}

BOOST_AUTO_TEST_CASE(unwrapped_periodic_variable_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::unwrapped_periodic)); }, k::kSensationInRange);
}

BOOST_AUTO_TEST_CASE(nan_reward_is_caught) {
  const auto e = require_violation([] { ct::check_environment(toy(Flaw::nan_reward)); }, k::kFiniteReward);
  BOOST_TEST(e.step() == 4);
}

BOOST_AUTO_TEST_CASE(unwritten_reward_is_caught) {
  const auto e = require_violation([] { ct::check_environment(toy(Flaw::no_reward_at_terminal)); }, k::kFiniteReward);
  BOOST_TEST(e.trial() == 1);
  BOOST_TEST(e.step() == 10);
}

BOOST_AUTO_TEST_CASE(description_changing_mid_trial_is_caught) {
  const auto e =
      require_violation([] { ct::check_environment(toy(Flaw::description_changes)); }, k::kDescriptionConstant);
  BOOST_TEST(e.step() == 1);
}

BOOST_AUTO_TEST_CASE(invalid_description_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::invalid_description)); }, k::kDescriptionValid);
}

BOOST_AUTO_TEST_CASE(environment_with_a_global_counter_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::global_counter)); }, k::kEnvironmentDeterminism);
}

BOOST_AUTO_TEST_CASE(environment_with_an_unseeded_generator_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::unseeded)); }, k::kEnvironmentDeterminism);
}

BOOST_AUTO_TEST_CASE(environment_mutating_the_callers_sensation_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::mutates_caller_sensation)); },
                    k::kCallerSensationUntouched);
}

BOOST_AUTO_TEST_CASE(environment_returning_the_callers_sensation_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::returns_caller_sensation)); },
                    k::kCallerSensationUntouched);
}

BOOST_AUTO_TEST_CASE(environment_misusing_a_reused_next_s_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::ignores_reused_next_s)); }, k::kSensationReuse);
}

BOOST_AUTO_TEST_CASE(wrong_sensation_size_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::wrong_size)); }, k::kSensationShape);
}

BOOST_AUTO_TEST_CASE(described_environment_without_real_sensations_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::not_real)); }, k::kSensationShape);
}

BOOST_AUTO_TEST_CASE(null_first_sensation_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::null_start)); }, k::kStartTrialSensation);
}

BOOST_AUTO_TEST_CASE(environment_throwing_mid_trial_is_caught) {
  const auto e = require_violation([] { ct::check_environment(toy(Flaw::throws_mid_trial)); }, k::kEnvironmentNoThrow);
  BOOST_TEST(std::string(e.what()).find("out of memory") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(environment_refusing_a_new_trial_after_terminal_is_caught) {
  const auto e = require_violation([] { ct::check_environment(toy(Flaw::start_fails_after_terminal)); }, k::kNewTrial);
  BOOST_TEST(e.trial() == 2);
}

BOOST_AUTO_TEST_CASE(out_of_range_action_neither_clipped_nor_refused_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::no_clip)); }, k::kEdgeActions);
  ct::ConformanceOptions lenient;
  lenient.check_edge_actions = false;
  ct::check_environment(toy(Flaw::no_clip), lenient);
}

BOOST_AUTO_TEST_CASE(out_of_range_action_refused_with_the_wrong_exception_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::throws_runtime_error_outside)); }, k::kEdgeActions);
}

BOOST_AUTO_TEST_CASE(out_of_range_action_giving_nan_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::nan_outside)); }, k::kEdgeActions);
}

BOOST_AUTO_TEST_CASE(range_end_refused_is_caught) {
  require_violation([] { ct::check_environment(toy(Flaw::refuses_range_end)); }, k::kEdgeActions);
}

// ------------------------------------------------------------ passing agents

BOOST_AUTO_TEST_CASE(toy_agent_conforms_on_every_kind_of_trial_end) {
  const auto report = ct::check_agent(toy_agent(), toy());
  BOOST_TEST_MESSAGE(report.summary());
  BOOST_TEST(report.skipped.empty());
  // Trial 0 cut, 1 terminal by the environment, 2 cut, 3 terminal at the
  // limit, 4 terminal by the environment.
  BOOST_TEST(report.cut_trials == 2);
  BOOST_TEST(report.terminal_trials == 3);
}

BOOST_AUTO_TEST_CASE(toy_agent_conforms_on_the_paper_environments) {
  const auto di = ct::check_agent(toy_agent(AgentFlaw::none, -1.0, 1.0, 2),
                                  [] { return std::make_unique<rli::DoubleIntegrator>(); });
  BOOST_TEST(di.skipped.empty());
  const auto pendulum =
      ct::check_agent(toy_agent(AgentFlaw::none, -3.0, 3.0, 2), [] { return std::make_unique<rli::Pendulum>(); });
  BOOST_TEST(pendulum.was_checked(k::kActionInRange));
}

BOOST_AUTO_TEST_CASE(random_walk_pieces_conform) {
  const auto report = ct::check_agent([](std::uint64_t seed) { return std::make_unique<RandomWalkAgent>(seed); },
                                      [] { return std::make_unique<RandomWalk>(); });
  BOOST_TEST_MESSAGE(report.summary());
  BOOST_TEST(!report.was_checked(k::kActionInRange));  // no description
  BOOST_TEST(report.was_checked(k::kAgentCopiesSensations));
}

BOOST_AUTO_TEST_CASE(one_trial_skips_what_needs_two) {
  ct::ConformanceOptions once;
  once.trials = 1;
  const auto report = ct::check_agent(toy_agent(), toy(), once);
  BOOST_TEST(!report.was_checked(k::kNewTrial));
  BOOST_TEST(!report.was_checked(k::kTerminalAccepted));
}

// ------------------------------------------------------------ broken agents

BOOST_AUTO_TEST_CASE(agent_returning_null_on_a_sensation_is_caught) {
  const auto e = require_violation([] { ct::check_agent(toy_agent(AgentFlaw::null_on_step), toy()); },
                                   k::kActionForSensation);
  BOOST_TEST(e.step() == 5);
  require_violation([] { ct::check_agent(toy_agent(AgentFlaw::null_on_start), toy()); }, k::kActionForSensation);
}

BOOST_AUTO_TEST_CASE(agent_throwing_on_terminal_state_is_caught) {
  require_violation([] { ct::check_agent(toy_agent(AgentFlaw::throws_on_terminal), toy()); }, k::kTerminalAccepted);
}

BOOST_AUTO_TEST_CASE(agent_keeping_a_pointer_to_the_sensation_is_caught) {
  require_violation([] { ct::check_agent(toy_agent(AgentFlaw::keeps_pointer), toy()); }, k::kAgentCopiesSensations);
}

BOOST_AUTO_TEST_CASE(agent_acting_out_of_range_is_caught) {
  const auto e = require_violation([] { ct::check_agent(toy_agent(AgentFlaw::out_of_range), toy()); },
                                   k::kActionInRange);
  BOOST_TEST(e.step() == 3);
  ct::ConformanceOptions lenient;
  lenient.check_ranges = false;
  ct::check_agent(toy_agent(AgentFlaw::out_of_range), toy(), lenient);
}

BOOST_AUTO_TEST_CASE(agent_with_the_wrong_action_size_is_caught) {
  require_violation([] { ct::check_agent(toy_agent(AgentFlaw::wrong_size), toy()); }, k::kActionShape);
  require_violation([] { ct::check_agent(toy_agent(AgentFlaw::not_real), toy()); }, k::kActionShape);
}

BOOST_AUTO_TEST_CASE(agent_returning_nan_is_caught) {
  require_violation([] { ct::check_agent(toy_agent(AgentFlaw::nan_action), toy()); }, k::kFiniteAction);
}

BOOST_AUTO_TEST_CASE(non_deterministic_agents_are_caught) {
  require_violation([] { ct::check_agent(toy_agent(AgentFlaw::global_counter), toy()); }, k::kAgentDeterminism);
  require_violation([] { ct::check_agent(toy_agent(AgentFlaw::unseeded), toy()); }, k::kAgentDeterminism);
}

BOOST_AUTO_TEST_CASE(agent_refusing_a_new_trial_after_a_cut_is_caught) {
  const auto e = require_violation([] { ct::check_agent(toy_agent(AgentFlaw::needs_terminal), toy()); }, k::kNewTrial);
  BOOST_TEST(e.trial() == 1);
  BOOST_TEST(std::string(e.what()).find("cut") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(agent_throwing_on_a_sensation_is_caught) {
  require_violation([] { ct::check_agent(toy_agent(AgentFlaw::wrong_state_size), toy()); }, k::kAgentNoThrow);
}

BOOST_AUTO_TEST_CASE(check_agent_blames_the_environment_for_its_own_faults) {
  require_violation([] { ct::check_agent(toy_agent(), toy(Flaw::unseeded)); }, k::kEnvironmentDeterminism);
  require_violation([] { ct::check_agent(toy_agent(), toy(Flaw::ignores_reused_next_s)); }, k::kSensationReuse);
  require_violation([] { ct::check_agent(toy_agent(), toy(Flaw::null_start)); }, k::kStartTrialSensation);
}
