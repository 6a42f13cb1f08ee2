#include "rlinterface/testing/conformance.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <optional>
#include <typeinfo>
#include <utility>

#if __has_include(<cxxabi.h>)
#include <cxxabi.h>
#endif

#include "rlinterface/environment_description.h"
#include "rlinterface/real_vector.h"

namespace rli::testing {

namespace {

using Description = EnvironmentDescription;
namespace c = contract;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The shortest text that reads back as v: a reader can compare two values
// that differ in the last bit.
std::string num(double v) {
  char buffer[64];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, end);
}

std::string type_name(const std::type_info& type) {
#if __has_include(<cxxabi.h>)
  int status = 0;
  char* readable = abi::__cxa_demangle(type.name(), nullptr, nullptr, &status);
  if (status == 0 && readable != nullptr) {
    std::string name(readable);
    std::free(readable);
    return name;
  }
#endif
  return type.name();
}

std::string show(const RealVector& x) {
  std::string s = "(";
  for (std::size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + num(x[i]);
  return s + ")";
}

std::string show(const VariableRange& v) {
  return "'" + v.name + "' [" + num(v.lo) + ", " + num(v.hi) + "]" + (v.periodic ? " periodic" : "");
}

std::string message_of(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return x.what();
  } catch (...) {
    return "an exception not derived from std::exception";
  }
}

// Where a check is, for the message.
struct Where {
  int trial = -1;
  std::int64_t step = -1;
  std::string run;
};

[[noreturn]] void fail(std::string_view contract, const Where& w, const std::string& detail) {
  throw ConformanceError(std::string(contract), w.trial, w.step, w.run.empty() ? detail : detail + " [" + w.run + "]");
}

// Calls user code; anything it throws becomes a violation of `contract`.
template <class F>
decltype(auto) guarded(F&& f, std::string_view contract, const Where& w, const std::string& call) {
  try {
    return f();
  } catch (...) {
    fail(contract, w, call + " threw: " + message_of(std::current_exception()));
  }
}

// What the harness keeps of a sensation or an action: its type, and its
// values when it is a RealSensation / RealAction. Kept by value because the
// objects themselves may be reused or overwritten.
struct Observed {
  const std::type_info* type = nullptr;  // nullptr: TERMINAL_STATE, or no action
  bool real = false;
  RealVector x;
};

Observed observe(const Sensation* s) {
  Observed o;
  if (s == nullptr) return o;
  o.type = &typeid(*s);
  if (const auto* rs = dynamic_cast<const RealSensation*>(s)) {
    o.real = true;
    o.x = rs->x;
  }
  return o;
}

Observed observe(const Action* a) {
  Observed o;
  if (a == nullptr) return o;
  o.type = &typeid(*a);
  if (const auto* ra = dynamic_cast<const RealAction*>(a)) {
    o.real = true;
    o.x = ra->u;
  }
  return o;
}

std::string show_sensation(const Observed& o) {
  if (o.type == nullptr) return "TERMINAL_STATE";
  if (o.real) return "sensation " + show(o.x);
  return "a sensation of type " + type_name(*o.type);
}

std::string show_action(const Observed& o) {
  if (o.type == nullptr) return "no action (null)";
  if (o.real) return "action " + show(o.x);
  return "an action of type " + type_name(*o.type);
}

// Equal values compare equal bit for bit in practice; NaN never does, which
// is what the comparisons want (a reference value is always finite).
bool same(const Observed& a, const Observed& b) {
  if ((a.type == nullptr) != (b.type == nullptr)) return false;
  if (a.type == nullptr) return true;
  return *a.type == *b.type && a.real == b.real && (!a.real || a.x == b.x);
}

void scribble(Sensation* s) {
  if (auto* rs = dynamic_cast<RealSensation*>(s))
    for (double& v : rs->x.span()) v = kNaN;
}

std::optional<std::string> difference(const Description& was, const Description& now) {
  auto list = [](const std::vector<VariableRange>& a, const std::vector<VariableRange>& b,
                 const std::string& kind) -> std::optional<std::string> {
    if (a.size() != b.size())
      return std::to_string(a.size()) + " " + kind + " variables became " + std::to_string(b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].name != b[i].name || a[i].lo != b[i].lo || a[i].hi != b[i].hi || a[i].periodic != b[i].periodic)
        return kind + " variable " + std::to_string(i) + " was " + show(a[i]) + ", became " + show(b[i]);
    return std::nullopt;
  };
  if (auto d = list(was.state, now.state, "state")) return d;
  return list(was.action, now.action, "action");
}

struct Problem {
  std::string_view contract;
  std::string detail;
};

std::optional<Problem> range_problem(const RealVector& x, const std::vector<VariableRange>& ranges, const char* kind,
                                     double tolerance, std::string_view contract) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    const VariableRange& r = ranges[i];
    if (x[i] >= r.lo - tolerance && x[i] <= r.hi + tolerance) continue;
    return Problem{contract, std::string(kind) + " variable " + std::to_string(i) + " '" + r.name + "' = " +
                                 num(x[i]) + " is outside [" + num(r.lo) + ", " + num(r.hi) + "] (tolerance " +
                                 num(tolerance) + ")"};
  }
  return std::nullopt;
}

// The first problem of a non-terminal sensation.
std::optional<Problem> sensation_problem(const Observed& o, const std::optional<Description>& d,
                                         const ConformanceOptions& options) {
  if (!o.real) {
    if (d) return Problem{c::kSensationShape, show_sensation(o) + ", not the RealSensation of a DescribedEnvironment"};
    return std::nullopt;
  }
  if (d && o.x.size() != d->state_size())
    return Problem{c::kSensationShape, "a sensation of " + std::to_string(o.x.size()) + " values " + show(o.x) +
                                           "; the description's state size is " +
                                           std::to_string(d->state_size())};
  for (std::size_t i = 0; i < o.x.size(); ++i)
    if (!std::isfinite(o.x[i]))
      return Problem{c::kFiniteSensation, "sensation value " + std::to_string(i) + " is " + num(o.x[i])};
  if (d && options.check_ranges)
    return range_problem(o.x, d->state, "state", options.range_tolerance, c::kSensationInRange);
  return std::nullopt;
}

// The first problem of an action returned for a non-terminal sensation.
std::optional<Problem> action_problem(const Observed& o, const std::optional<Description>& d,
                                      const ConformanceOptions& options) {
  if (!o.real) {
    if (d) return Problem{c::kActionShape, show_action(o) + ", not the RealAction a DescribedEnvironment takes"};
    return std::nullopt;
  }
  if (d && o.x.size() != d->action_size())
    return Problem{c::kActionShape, "an action of " + std::to_string(o.x.size()) + " values " + show(o.x) +
                                        "; the description's action size is " +
                                        std::to_string(d->action_size())};
  for (std::size_t i = 0; i < o.x.size(); ++i)
    if (!std::isfinite(o.x[i]))
      return Problem{c::kFiniteAction, "action value " + std::to_string(i) + " is " + num(o.x[i])};
  if (d && options.check_ranges)
    return range_problem(o.x, d->action, "action", options.range_tolerance, c::kActionInRange);
  return std::nullopt;
}

// The description of `e`, if any; a description that throws or does not
// validate breaks its contract.
std::optional<Description> description_of(const Environment& e, const Where& w) {
  std::optional<Description> d = guarded([&] { return describe(e); }, c::kDescriptionValid, w, "description()");
  if (d) {
    try {
      d->validate();
    } catch (const std::invalid_argument& x) {
      fail(c::kDescriptionValid, w, x.what());
    }
  }
  return d;
}

void check_description_constant(const Environment& e, const std::optional<Description>& first, const Where& w) {
  if (!first) return;
  const Description now = guarded([&] { return static_cast<const DescribedEnvironment&>(e).description(); },
                                  c::kDescriptionConstant, w, "description()");
  if (auto diff = difference(*first, now)) fail(c::kDescriptionConstant, w, "description() changed: " + *diff);
}

std::unique_ptr<Environment> make_environment(const EnvironmentFactory& factory, const Where& w, const char* caller) {
  std::unique_ptr<Environment> e = factory();
  if (!e) throw std::invalid_argument(std::string(caller) + ": the EnvironmentFactory returned no environment");
  guarded([&] { e->init(0, nullptr); }, c::kEnvironmentNoThrow, w, "Environment::init(0, nullptr)");
  return e;
}

void add(std::vector<std::string>& list, std::string_view contract) { list.emplace_back(contract); }
void skip(ConformanceReport& r, std::string_view contract, const std::string& why) {
  r.skipped.push_back(std::string(contract) + ": " + why);
}

// ---------------------------------------------------------------- environment

enum class EnvRunKind { reference, repeat, reuse };

struct EnvRun {
  EnvRunKind kind;
  std::string name;
  std::unique_ptr<Environment> env;
  std::optional<Description> description;
  std::unique_ptr<Sensation> current;
  std::unique_ptr<Sensation> spare;  // run 3 only: handed back as next_s
};

// The contract a difference from run 1 breaks.
std::string_view divergence(EnvRunKind kind) {
  return kind == EnvRunKind::reuse ? c::kSensationReuse : c::kEnvironmentDeterminism;
}

std::string divergence_detail(EnvRunKind kind) {
  return kind == EnvRunKind::reuse
             ? "with next_s arriving holding an earlier sensation (overwritten with NaN), the environment gave "
             : "a second fresh environment under the same actions gave ";
}

class EnvironmentChecker {
 public:
  EnvironmentChecker(const EnvironmentFactory& factory, const ConformanceOptions& options, ActionSampler sampler)
      : factory_(factory), options_(options), sampler_(std::move(sampler)) {}

  ConformanceReport run() {
    make_runs();
    const std::optional<Description>& d = runs_[0].description;
    if (!sampler_) {
      if (!d)
        throw std::invalid_argument(
            "check_environment: the environment is not a DescribedEnvironment, so the default actions (uniform in "
            "the described action ranges) are unknown; pass an ActionSampler");
      sampler_ = [ranges = d->action](Random& random) -> std::unique_ptr<Action> {
        RealVector u(ranges.size());
        for (std::size_t i = 0; i < ranges.size(); ++i) u[i] = random.uniform(ranges[i].lo, ranges[i].hi);
        return std::make_unique<RealAction>(u);
      };
    }
    Random random(options_.seed);
    std::string previous_end;
    for (int t = 0; t < options_.trials; ++t) {
      for (auto& r : runs_) start(r, t, previous_end);
      bool terminal = false;
      for (std::int64_t k = 1; k <= options_.max_steps && !terminal; ++k) {
        std::unique_ptr<Action> action = sampler_(random);
        if (!action) throw std::invalid_argument("check_environment: the ActionSampler returned no action");
        for (auto& r : runs_) terminal = step(r, *action, t, k);
      }
      if (terminal) {
        ++report_.terminal_trials;
        previous_end = "a trial that ended with TERMINAL_STATE";
      } else {
        ++report_.cut_trials;
        previous_end = "a trial cut at max_steps";
      }
    }
    if (d && options_.check_edge_actions) check_edge_actions(*d);
    fill_report();
    return std::move(report_);
  }

 private:
  void make_runs() {
    const std::array<std::pair<EnvRunKind, const char*>, 3> kinds{{
        {EnvRunKind::reference, "run 1: next_s arrives null"},
        {EnvRunKind::repeat, "run 2: a second environment under the same actions"},
        {EnvRunKind::reuse, "run 3: next_s arrives holding an earlier sensation, overwritten with NaN"},
    }};
    for (const auto& [kind, name] : kinds) {
      EnvRun r{kind, name, nullptr, std::nullopt, nullptr, nullptr};
      const Where w{-1, -1, r.name};
      r.env = make_environment(factory_, w, "check_environment");
      r.description = description_of(*r.env, w);
      if (kind != EnvRunKind::reference) {
        const auto& ref = runs_[0].description;
        if (r.description.has_value() != ref.has_value())
          fail(c::kEnvironmentDeterminism, w, "one fresh environment is described and another is not");
        if (ref)
          if (auto diff = difference(*ref, *r.description))
            fail(c::kEnvironmentDeterminism, w, "two fresh environments describe themselves differently: " + *diff);
      }
      runs_.push_back(std::move(r));
    }
  }

  void start(EnvRun& r, int t, const std::string& previous_end) {
    const Where w{t, 0, r.name};
    std::string_view contract = t == 0 ? c::kEnvironmentNoThrow : c::kNewTrial;
    if (r.kind != EnvRunKind::reference) contract = divergence(r.kind);
    const std::string call = t == 0 ? "Environment::start_trial" : "Environment::start_trial after " + previous_end;
    r.current = guarded([&] { return r.env->start_trial(); }, contract, w, call);
    if (!r.current) fail(c::kStartTrialSensation, w, call + " returned null");
    check_description_constant(*r.env, r.description, w);
    compare_or_check(r, observe(r.current.get()), std::nullopt, w);
  }

  // One step of run r; returns true at TERMINAL_STATE.
  bool step(EnvRun& r, const Action& action, int t, std::int64_t k) {
    const Where w{t, k, r.name};
    std::unique_ptr<Sensation> next;
    if (r.kind == EnvRunKind::reuse) {
      next = std::move(r.spare);
      scribble(next.get());  // its old values mean nothing: the environment must overwrite them
    }
    const Observed before = observe(r.current.get());
    double reward = kNaN;  // an environment that does not write the reward is caught as non-finite
    const std::string_view contract = r.kind == EnvRunKind::reference ? c::kEnvironmentNoThrow : divergence(r.kind);
    guarded([&] { r.env->step(action, next, reward); }, contract, w, "Environment::step");
    ++report_.steps;
    if (next && next.get() == r.current.get()) {
      (void)next.release();  // the caller's unique_ptr keeps the sole ownership
      fail(c::kCallerSensationUntouched, w,
           "step put the caller's current sensation into next_s: the same object would have two owners");
    }
    const Observed after = observe(r.current.get());
    if (!same(before, after))
      fail(c::kCallerSensationUntouched, w,
           "step changed the caller's current sensation from " + show_sensation(before) + " to " +
               show_sensation(after) + "; it belongs to the caller once returned");
    check_description_constant(*r.env, r.description, w);
    compare_or_check(r, observe(next.get()), reward, w);
    if (!next) return true;
    if (r.kind == EnvRunKind::reuse)
      r.spare = std::exchange(r.current, std::move(next));
    else
      r.current = std::move(next);
    return false;
  }

  // Run 1 is checked; runs 2 and 3 must equal it (so they are checked too).
  void compare_or_check(const EnvRun& r, const Observed& s, std::optional<double> reward, const Where& w) {
    if (r.kind == EnvRunKind::reference) {
      ref_sensation_ = s;
      ref_reward_ = reward;
      if (s.real) saw_real_ = true;
      if (reward && !std::isfinite(*reward))
        fail(c::kFiniteReward, w, "reward = " + num(*reward) + " (or step did not write the reward)");
      if (s.type)
        if (auto p = sensation_problem(s, r.description, options_)) fail(p->contract, w, p->detail);
      return;
    }
    if (!same(s, ref_sensation_))
      fail(divergence(r.kind), w,
           divergence_detail(r.kind) + show_sensation(s) + " where run 1 had " + show_sensation(ref_sensation_));
    if (reward && !(*reward == *ref_reward_))
      fail(divergence(r.kind), w,
           divergence_detail(r.kind) + "reward " + num(*reward) + " where run 1 had " + num(*ref_reward_));
  }

  // Each action variable at its range ends (must be accepted) and just and
  // far beyond them (must be clipped or refused with std::invalid_argument),
  // on fresh environments from their start state; the other variables are
  // random within range.
  void check_edge_actions(const Description& d) {
    Random random(options_.seed, 1);
    for (std::size_t i = 0; i < d.action_size(); ++i) {
      const VariableRange& r = d.action[i];
      const double width = r.hi - r.lo;
      struct Edge {
        double value;
        const char* what;
        bool inside;
      };
      const std::array<Edge, 6> edges{{{r.lo, "the low end", true},
                                       {r.hi, "the high end", true},
                                       {r.lo - 1e-6 * width, "just below the range", false},
                                       {r.hi + 1e-6 * width, "just above the range", false},
                                       {r.lo - width, "far below the range", false},
                                       {r.hi + width, "far above the range", false}}};
      for (const Edge& e : edges) {
        RealVector u(d.action_size());
        for (std::size_t j = 0; j < u.size(); ++j) u[j] = random.uniform(d.action[j].lo, d.action[j].hi);
        u[i] = e.value;
        const Where w{0, 1,
                      "edge actions: action variable " + std::to_string(i) + " '" + r.name + "' = " + num(e.value) +
                          " (" + e.what + ") from the start state"};
        edge_case(d, u, i, e.inside, w);
      }
    }
  }

  void edge_case(const Description& d, const RealVector& u, std::size_t i, bool inside, const Where& w) {
    Observed s;
    double reward = kNaN;
    if (!edge_step(u, inside, w, s, reward)) return;  // refused: allowed outside the range
    if (!std::isfinite(reward)) fail(c::kEdgeActions, w, "reward = " + num(reward));
    if (s.type)
      if (auto p = sensation_problem(s, d, options_))
        fail(c::kEdgeActions, w, std::string(p->contract) + ": " + p->detail);
    if (inside) return;
    RealVector clipped = u;
    clipped[i] = std::clamp(u[i], d.action[i].lo, d.action[i].hi);
    Observed cs;
    double creward = kNaN;
    edge_step(clipped, true, w, cs, creward);
    if (!same(s, cs) || !(reward == creward))
      fail(c::kEdgeActions, w,
           "the action " + show(u) + " was neither clipped nor refused with std::invalid_argument: it gave " +
               show_sensation(s) + ", reward " + num(reward) + "; the clipped action " + show(clipped) + " gives " +
               show_sensation(cs) + ", reward " + num(creward));
  }

  // Applies u on a fresh environment; false when refused with invalid_argument.
  bool edge_step(const RealVector& u, bool inside, const Where& w, Observed& s, double& reward) {
    auto env = make_environment(factory_, w, "check_environment");
    // Kept alive over the step, as a caller would.
    const auto first =
        guarded([&] { return env->start_trial(); }, c::kEnvironmentNoThrow, w, "Environment::start_trial");
    if (!first) fail(c::kStartTrialSensation, w, "Environment::start_trial returned null");
    std::unique_ptr<Sensation> next;
    try {
      env->step(RealAction(u), next, reward);
    } catch (const std::invalid_argument& x) {
      if (inside) fail(c::kEdgeActions, w, "the action " + show(u) + " inside its range was refused: " + x.what());
      return false;
    } catch (...) {
      fail(c::kEdgeActions, w,
           "step threw on the action " + show(u) + (inside ? "" : " with something other than std::invalid_argument") +
               ": " + message_of(std::current_exception()));
    }
    ++report_.steps;
    s = observe(next.get());
    return true;
  }

  void fill_report() {
    const bool described = runs_[0].description.has_value();
    for (auto k : {c::kEnvironmentNoThrow, c::kStartTrialSensation, c::kFiniteReward, c::kCallerSensationUntouched,
                   c::kEnvironmentDeterminism, c::kSensationReuse})
      add(report_.checked, k);
    if (options_.trials >= 2) add(report_.checked, c::kNewTrial);
    else skip(report_, c::kNewTrial, "trials < 2");
    if (saw_real_) add(report_.checked, c::kFiniteSensation);
    else skip(report_, c::kFiniteSensation, "no RealSensation");
    const std::string undescribed = "not a DescribedEnvironment";
    for (auto k : {c::kDescriptionValid, c::kDescriptionConstant, c::kSensationShape}) {
      if (described) add(report_.checked, k);
      else skip(report_, k, undescribed);
    }
    if (!described) skip(report_, c::kSensationInRange, undescribed);
    else if (!options_.check_ranges) skip(report_, c::kSensationInRange, "check_ranges is false");
    else add(report_.checked, c::kSensationInRange);
    if (!described) skip(report_, c::kEdgeActions, undescribed);
    else if (!options_.check_edge_actions) skip(report_, c::kEdgeActions, "check_edge_actions is false");
    else add(report_.checked, c::kEdgeActions);
  }

  const EnvironmentFactory& factory_;
  const ConformanceOptions& options_;
  ActionSampler sampler_;
  std::vector<EnvRun> runs_;
  Observed ref_sensation_;
  std::optional<double> ref_reward_;
  bool saw_real_ = false;
  ConformanceReport report_;
};

// ---------------------------------------------------------------- agent

enum class AgentRunKind { reference, repeat, scribble };

struct AgentRun {
  AgentRunKind kind;
  std::string name;
  std::unique_ptr<Environment> env;
  std::unique_ptr<Agent> agent;
  std::unique_ptr<Sensation> current;
  std::unique_ptr<Sensation> spare;  // handed back as next_s, as Simulation does
  std::unique_ptr<Action> action;
};

class AgentChecker {
 public:
  AgentChecker(const AgentFactory& agents, const EnvironmentFactory& environments, const ConformanceOptions& options)
      : agents_(agents), environments_(environments), options_(options) {}

  ConformanceReport run() {
    make_runs();
    std::string previous_end;
    for (int t = 0; t < options_.trials; ++t) {
      for (auto& r : runs_) start(r, t, previous_end);
      // Even trials are cut at max_steps without telling the agent
      // (Simulation::trials); odd ones end with TERMINAL_STATE there (TimeLimit).
      const bool tell_at_limit = t % 2 == 1;
      End end = End::none;
      for (std::int64_t k = 1; k <= options_.max_steps && end == End::none; ++k) {
        const bool at_limit = k == options_.max_steps && tell_at_limit;
        for (auto& r : runs_) end = step(r, t, k, at_limit);  // the runs agree, or step threw
      }
      if (end == End::none) {
        ++report_.cut_trials;
        previous_end = "a trial cut at max_steps (the agent not told)";
      } else {
        ++report_.terminal_trials;
        previous_end = end == End::environment ? "a trial that ended with TERMINAL_STATE"
                                               : "a trial that ended with TERMINAL_STATE at max_steps";
      }
    }
    fill_report();
    return std::move(report_);
  }

 private:
  void make_runs() {
    const std::array<std::pair<AgentRunKind, const char*>, 3> kinds{{
        {AgentRunKind::reference, "run 1"},
        {AgentRunKind::repeat, "run 2: a second agent from the same seed, on a second environment"},
        {AgentRunKind::scribble, "run 3: each RealSensation overwritten with NaN once the agent's call returned"},
    }};
    for (const auto& [kind, name] : kinds) {
      AgentRun r{kind, name, nullptr, nullptr, nullptr, nullptr, nullptr};
      const Where w{-1, -1, r.name};
      r.env = make_environment(environments_, w, "check_agent");
      if (kind == AgentRunKind::reference) description_ = description_of(*r.env, w);
      r.agent = agents_(options_.seed);
      if (!r.agent) throw std::invalid_argument("check_agent: the AgentFactory returned no agent");
      guarded([&] { r.agent->init(0, nullptr); }, c::kAgentNoThrow, w, "Agent::init(0, nullptr)");
      runs_.push_back(std::move(r));
    }
  }

  // The contract a difference from run 1 in the agent's behaviour breaks.
  static std::string_view agent_divergence(AgentRunKind kind) {
    return kind == AgentRunKind::scribble ? c::kAgentCopiesSensations : c::kAgentDeterminism;
  }
  // ... and in the environment's (given the same actions).
  static std::string_view environment_divergence(AgentRunKind kind) {
    return kind == AgentRunKind::scribble ? c::kSensationReuse : c::kEnvironmentDeterminism;
  }

  void start(AgentRun& r, int t, const std::string& previous_end) {
    const Where w{t, 0, r.name};
    const bool ref = r.kind == AgentRunKind::reference;
    std::string_view contract = ref ? (t == 0 ? c::kEnvironmentNoThrow : c::kNewTrial) : environment_divergence(r.kind);
    const std::string after = t == 0 ? "" : " after " + previous_end;
    r.current = guarded([&] { return r.env->start_trial(); }, contract, w, "Environment::start_trial" + after);
    if (!r.current) fail(c::kStartTrialSensation, w, "Environment::start_trial" + after + " returned null");
    compare_environment(r, observe(r.current.get()), std::nullopt, w);

    contract = ref ? (t == 0 ? c::kAgentNoThrow : c::kNewTrial) : agent_divergence(r.kind);
    r.action = guarded([&] { return r.agent->start_trial(*r.current); }, contract, w, "Agent::start_trial" + after);
    if (r.kind == AgentRunKind::scribble) scribble(r.current.get());
    compare_action(r, observe(r.action.get()), w, "start_trial");
  }

  // How a step ended the trial: not, by the environment's TERMINAL_STATE, or
  // by the harness's at max_steps.
  enum class End { none, environment, limit };

  End step(AgentRun& r, int t, std::int64_t k, bool terminal_at_limit) {
    const Where w{t, k, r.name};
    const bool ref = r.kind == AgentRunKind::reference;
    std::unique_ptr<Sensation> next = std::move(r.spare);
    double reward = 0.0;
    guarded([&] { r.env->step(*r.action, next, reward); },
            ref ? c::kEnvironmentNoThrow : environment_divergence(r.kind), w, "Environment::step");
    ++report_.steps;
    compare_environment(r, observe(next.get()), reward, w);
    if (!next || terminal_at_limit) {
      const End end = next ? End::limit : End::environment;
      next.reset();  // as TimeLimit does at the limit
      // The returned action, null or not, is ignored.
      guarded([&] { return r.agent->step(TERMINAL_STATE, reward); },
              ref ? c::kTerminalAccepted : agent_divergence(r.kind), w, "Agent::step(TERMINAL_STATE, reward)");
      saw_terminal_ = true;
      return end;
    }
    std::unique_ptr<Action> a = guarded([&] { return r.agent->step(next.get(), reward); },
                                        ref ? c::kAgentNoThrow : agent_divergence(r.kind), w, "Agent::step");
    if (r.kind == AgentRunKind::scribble) scribble(next.get());
    compare_action(r, observe(a.get()), w, "step");
    r.spare = std::exchange(r.current, std::move(next));
    r.action = std::move(a);
    return End::none;
  }

  void compare_environment(const AgentRun& r, const Observed& s, std::optional<double> reward, const Where& w) {
    if (r.kind == AgentRunKind::reference) {
      ref_sensation_ = s;
      ref_reward_ = reward;
      if (s.real) saw_real_sensation_ = true;
      return;
    }
    const std::string what = r.kind == AgentRunKind::scribble
                                 ? "once the sensations it had returned were overwritten, the environment gave "
                                 : "a second fresh environment under the same actions gave ";
    const std::string hint = " (check the environment with check_environment)";
    if (!same(s, ref_sensation_))
      fail(environment_divergence(r.kind), w,
           what + show_sensation(s) + " where run 1 had " + show_sensation(ref_sensation_) + hint);
    if (reward && !(*reward == *ref_reward_))
      fail(environment_divergence(r.kind), w,
           what + "reward " + num(*reward) + " where run 1 had " + num(*ref_reward_) + hint);
  }

  void compare_action(const AgentRun& r, const Observed& a, const Where& w, const char* call) {
    if (r.kind == AgentRunKind::reference) {
      ref_action_ = a;
      if (!a.type) fail(c::kActionForSensation, w, std::string("Agent::") + call + " returned null on " +
                                                       show_sensation(ref_sensation_));
      if (a.real) saw_real_action_ = true;
      if (auto p = action_problem(a, description_, options_)) fail(p->contract, w, p->detail);
      return;
    }
    if (!same(a, ref_action_))
      fail(agent_divergence(r.kind), w,
           std::string("Agent::") + call + " returned " + show_action(a) + " where run 1 had " +
               show_action(ref_action_) +
               (r.kind == AgentRunKind::scribble
                    ? ": the agent reads a sensation after its call returned instead of copying it"
                    : ": the same seed must give the same actions"));
  }

  void fill_report() {
    for (auto k : {c::kAgentNoThrow, c::kActionForSensation, c::kAgentDeterminism}) add(report_.checked, k);
    if (saw_terminal_) add(report_.checked, c::kTerminalAccepted);
    else skip(report_, c::kTerminalAccepted, "no TERMINAL_STATE (trials < 2, none by the environment)");
    if (options_.trials >= 2) add(report_.checked, c::kNewTrial);
    else skip(report_, c::kNewTrial, "trials < 2");
    if (saw_real_sensation_) add(report_.checked, c::kAgentCopiesSensations);
    else skip(report_, c::kAgentCopiesSensations, "no RealSensation to overwrite");
    if (description_) add(report_.checked, c::kActionShape);
    else skip(report_, c::kActionShape, "the environment is not a DescribedEnvironment");
    if (saw_real_action_) add(report_.checked, c::kFiniteAction);
    else skip(report_, c::kFiniteAction, "no RealAction");
    if (!description_) skip(report_, c::kActionInRange, "the environment is not a DescribedEnvironment");
    else if (!options_.check_ranges) skip(report_, c::kActionInRange, "check_ranges is false");
    else add(report_.checked, c::kActionInRange);
  }

  const AgentFactory& agents_;
  const EnvironmentFactory& environments_;
  const ConformanceOptions& options_;
  std::vector<AgentRun> runs_;
  std::optional<Description> description_;
  Observed ref_sensation_;
  std::optional<double> ref_reward_;
  Observed ref_action_;
  bool saw_real_sensation_ = false;
  bool saw_real_action_ = false;
  bool saw_terminal_ = false;
  ConformanceReport report_;
};

std::string where_text(int trial, std::int64_t step) {
  if (trial < 0) return "";
  return " at trial " + std::to_string(trial) + (step < 0 ? "" : ", step " + std::to_string(step));
}

}  // namespace

void ConformanceOptions::validate() const {
  if (trials < 1) throw std::invalid_argument("ConformanceOptions.trials must be >= 1, got " + std::to_string(trials));
  if (max_steps < 1)
    throw std::invalid_argument("ConformanceOptions.max_steps must be >= 1, got " + std::to_string(max_steps));
  if (!std::isfinite(range_tolerance) || range_tolerance < 0.0)
    throw std::invalid_argument("ConformanceOptions.range_tolerance must be finite and >= 0, got " +
                                num(range_tolerance));
}

ConformanceError::ConformanceError(std::string contract, int trial, std::int64_t step, const std::string& detail)
    : std::runtime_error("conformance: \"" + contract + "\" violated" + where_text(trial, step) + ": " + detail),
      contract_(std::move(contract)),
      trial_(trial),
      step_(step) {}

bool ConformanceReport::was_checked(std::string_view contract) const {
  return std::find(checked.begin(), checked.end(), contract) != checked.end();
}

std::string ConformanceReport::summary() const {
  std::string s = std::to_string(checked.size()) + " contracts held over " + std::to_string(steps) + " steps (" +
                  std::to_string(terminal_trials) + " trials ended with TERMINAL_STATE, " +
                  std::to_string(cut_trials) + " cut)";
  if (!skipped.empty()) {
    s += "; skipped:";
    for (const auto& k : skipped) s += " [" + k + "]";
  }
  return s;
}

ConformanceReport check_environment(const EnvironmentFactory& factory, const ConformanceOptions& options,
                                    const ActionSampler& sampler) {
  options.validate();
  if (!factory) throw std::invalid_argument("check_environment: empty EnvironmentFactory");
  return EnvironmentChecker(factory, options, sampler).run();
}

ConformanceReport check_agent(const AgentFactory& agent_factory, const EnvironmentFactory& environment_factory,
                              const ConformanceOptions& options) {
  options.validate();
  if (!agent_factory) throw std::invalid_argument("check_agent: empty AgentFactory");
  if (!environment_factory) throw std::invalid_argument("check_agent: empty EnvironmentFactory");
  return AgentChecker(agent_factory, environment_factory, options).run();
}

}  // namespace rli::testing
