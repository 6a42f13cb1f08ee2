#include "experiments/lib/memory_agents.h"

#include <boost/program_options.hpp>

#include "experiments/lib/cli.h"
#include "experiments/lib/text.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>


namespace po = boost::program_options;

namespace rli {

namespace {

// The option text of each enumeration (the names are the agents' to_string).
[[noreturn]] void bad_choice(const std::string& option, const std::string& value, const std::string& accepted) {
  throw std::invalid_argument(option + " = '" + value + "' is not accepted; accepted: " + accepted);
}

KernelForm parse_kernel_form(const std::string& s, const std::string& option) {
  if (s == "exp_d2_tau2") return KernelForm::exp_d2_tau2;
  if (s == "exp_d2_tau") return KernelForm::exp_d2_tau;
  bad_choice(option, s, "exp_d2_tau2 (exp(-d^2/tau^2)), exp_d2_tau (exp(-d^2/tau))");
}

ThresholdMode parse_threshold_mode(const std::string& s, const std::string& option) {
  if (s == "distance") return ThresholdMode::distance;
  if (s == "squared") return ThresholdMode::squared;
  bad_choice(option, s, "distance, squared");
}

DistanceScaling parse_distance_scaling(const std::string& s, const std::string& option) {
  if (s == "raw") return DistanceScaling::raw;
  if (s == "range") return DistanceScaling::range;
  bad_choice(option, s, "raw, range");
}

NewCaseValue parse_new_case_value(const std::string& s, const std::string& option) {
  if (s == "zero") return NewCaseValue::zero;
  if (s == "estimate") return NewCaseValue::estimate;
  bad_choice(option, s, "zero, estimate");
}

CaseAddition parse_case_addition(const std::string& s, const std::string& option) {
  if (s == "before") return CaseAddition::before;
  if (s == "after") return CaseAddition::after;
  bad_choice(option, s, "before, after");
}

NeighbourSearch parse_neighbour_search(const std::string& s, const std::string& option) {
  if (s == "grid") return NeighbourSearch::grid;
  if (s == "brute") return NeighbourSearch::brute;
  bad_choice(option, s, "grid, brute");
}

ActionTrace parse_action_trace(const std::string& s, const std::string& option) {
  if (s == "printed") return ActionTrace::printed;
  if (s == "gradient") return ActionTrace::gradient;
  bad_choice(option, s, "printed (eq. 23 as printed), gradient (the derivative of eqs. 18-19)");
}

ActionSpacing parse_action_spacing(const std::string& s, const std::string& option) {
  if (s == "skewed") return ActionSpacing::skewed;
  if (s == "raw") return ActionSpacing::raw;
  bad_choice(option, s, "skewed, raw");
}

// A string option converted into `field` by `parse` when po::notify runs.
template <class T, class Parse, class Show>
po::typed_value<std::string>* choice(T& field, Parse parse, Show show, const std::string& option) {
  return po::value<std::string>()->default_value(show(field))->notifier(
      [&field, parse, option](const std::string& s) { field = parse(s, option); });
}

std::string placement_to_string(ActionPlacement a) { return a == ActionPlacement::midpoints ? "midpoints" : "endpoints"; }

ActionPlacement parse_placement(const std::string& s, const std::string& option) {
  if (s == "midpoints") return ActionPlacement::midpoints;
  if (s == "endpoints") return ActionPlacement::endpoints;
  throw std::invalid_argument(option + " = '" + s + "' is not accepted; accepted: endpoints, midpoints");
}

}  // namespace

std::vector<double> parse_metric(const std::string& text) {
  std::vector<double> m;
  if (text.empty() || text == "identity") return m;
  std::string item;
  if (!text::parse_number_list(text, m, item))
    throw std::invalid_argument("case.metric: '" + item +
                                "' is not accepted; accepted: the matrix M row by row as comma-separated numbers "
                                "(e.g. 1,1,-1.75,1.75), or identity");
  return m;
}

std::string metric_to_string(const std::vector<double>& m) {
  if (m.empty()) return "identity";
  std::string s;
  for (double v : m) {
    if (!s.empty()) s += ',';
    s += format_number(v);
  }
  return s;
}

void add_instance_based_options(po::options_description& options, InstanceBasedParameters& p) {
  options.add_options()
      ("instance.tau_d", po::value(&p.tau_d)->default_value(p.tau_d, format_number(p.tau_d)),
       "density threshold: a case is added at the visited state-action point when its nearest case is farther "
       "than tau_d (> 0; Table 2: 0.06)")
      ("instance.tau_k", po::value(&p.tau_k)->default_value(p.tau_k, format_number(p.tau_k)),
       "smoothing parameter: the cases within tau_k are the neighbours (eq. 13) and tau_k is the kernel's width "
       "(> 0; Table 2: 0.06)")
      ("instance.kernel", choice(p.kernel, parse_kernel_form, [](KernelForm k) { return to_string(k); }, "instance.kernel"),
       "exp_d2_tau2: K(d) = exp(-d^2/tau_k^2) (section 3.3.3) | exp_d2_tau: K(d) = exp(-d^2/tau_k) (Table 2)")
      ("instance.threshold",
       choice(p.threshold, parse_threshold_mode, [](ThresholdMode t) { return to_string(t); }, "instance.threshold"),
       "distance: neighbours d <= tau_k, a new case when d_min > tau_d | squared: the same with d^2 in place of d")
      ("instance.scaling",
       choice(p.scaling, parse_distance_scaling, [](DistanceScaling d) { return to_string(d); }, "instance.scaling"),
       "raw: Euclidean distance on the (skewed) variables | range: each variable divided by its range's half-width")
      ("instance.wrap_periodic", po::value(&p.wrap_periodic)->default_value(p.wrap_periodic, p.wrap_periodic ? "true" : "false"),
       "true: differences of periodic variables (the pendulum's angle) by the shorter way round")
      ("instance.initial_value",
       choice(p.initial_value, parse_new_case_value, [](NewCaseValue v) { return to_string(v); }, "instance.initial_value"),
       "a new case's Q: zero | estimate (the current estimate at its position, eq. 14)")
      ("instance.addition",
       choice(p.addition, parse_case_addition, [](CaseAddition a) { return to_string(a); }, "instance.addition"),
       "before: a new case is among the neighbours whose traces the visit sets (eq. 16) | after: it starts with no "
       "trace")
      ("instance.max_cases", po::value(&p.max_cases)->default_value(p.max_cases),
       "memory bound (1 to 100000000); once reached no case is added and the refusals are counted")
      ("instance.search",
       choice(p.search, parse_neighbour_search, [](NeighbourSearch n) { return to_string(n); }, "instance.search"),
       "grid: uniform grid over the state variables | brute: scan the whole memory (same results, slower)");
}

void add_case_based_options(po::options_description& options, CaseBasedParameters& p) {
  options.add_options()
      ("case.tau_d", po::value(&p.tau_d)->default_value(p.tau_d, format_number(p.tau_d)),
       "density threshold on the state distance d^x: a case is added when the nearest case's d^x > tau_d "
       "(> 0; Table 3: 0.075; pendulum: 0.05 in the text, 0.06 in Table 5)")
      ("case.tau_kx", po::value(&p.tau_kx)->default_value(p.tau_kx, format_number(p.tau_kx)),
       "state smoothing parameter: neighbours d^x <= tau_kx (eq. 17), width of K^x (> 0; Table 3: 0.085; "
       "Table 5: 0.05)")
      ("case.tau_ku", po::value(&p.tau_ku)->default_value(p.tau_ku, format_number(p.tau_ku)),
       "action smoothing parameter: width of K^u (> 0; Tables 3, 5: 0.2)")
      ("case.rho", po::value(&p.rho)->default_value(p.rho, format_number(p.rho)),
       "blend between a case's state value and its action values, eq. 18 ([0, 1]; Tables 3, 5: 0.6)")
      ("case.actions", po::value(&p.actions)->default_value(p.actions),
       "actions per case (1 to 1000; Tables 3, 5: 6)")
      ("case.action_placement",
       choice(p.action_placement, parse_placement, placement_to_string, "case.action_placement"),
       "endpoints: N actions evenly spaced from a_min to a_max inclusive | midpoints: a_min + (j + 1/2)(a_max - a_min)/N")
      ("case.action_spacing",
       choice(p.action_spacing, parse_action_spacing, [](ActionSpacing a) { return to_string(a); }, "case.action_spacing"),
       "skewed: the case actions evenly spaced in skewed coordinates | raw: evenly spaced in the raw action, then skewed")
      ("case.metric", po::value<std::string>()->default_value(metric_to_string(p.metric))->notifier(
           [&p](const std::string& s) { p.metric = parse_metric(s); }),
       "the matrix M of d^x = sqrt(dx^T M^T M dx), row by row (state x state entries, non-singular; Tables 3, 5: "
       "1,1,-1.75,1.75) | identity: Euclidean")
      ("case.kernel", choice(p.kernel, parse_kernel_form, [](KernelForm k) { return to_string(k); }, "case.kernel"),
       "for K^x and K^u: exp_d2_tau2: exp(-d^2/tau^2) (section 3.3.3, Tables 3, 5) | exp_d2_tau: exp(-d^2/tau)")
      ("case.threshold",
       choice(p.threshold, parse_threshold_mode, [](ThresholdMode t) { return to_string(t); }, "case.threshold"),
       "distance: neighbours d^x <= tau_kx, a new case when d^x_min > tau_d | squared: the same with (d^x)^2")
      ("case.scaling", choice(p.scaling, parse_distance_scaling, [](DistanceScaling d) { return to_string(d); }, "case.scaling"),
       "raw: distances on the (skewed) variables | range: each variable divided by its range's half-width first")
      ("case.wrap_periodic", po::value(&p.wrap_periodic)->default_value(p.wrap_periodic, p.wrap_periodic ? "true" : "false"),
       "true: differences of periodic variables (the pendulum's angle) by the shorter way round")
      ("case.initial_value",
       choice(p.initial_value, parse_new_case_value, [](NewCaseValue v) { return to_string(v); }, "case.initial_value"),
       "a new case's values: zero | estimate (Q_i and Q_ij such that the case alone predicts the current estimate)")
      ("case.addition", choice(p.addition, parse_case_addition, [](CaseAddition a) { return to_string(a); }, "case.addition"),
       "before: a new case is among the neighbours whose traces the visit sets (eqs. 22, 23) | after: no trace")
      ("case.action_trace",
       choice(p.action_trace, parse_action_trace, [](ActionTrace a) { return to_string(a); }, "case.action_trace"),
       "printed: e_ij = rho K^u/sum K^u (eq. 23 as printed) | gradient: times the case's K^x/sum K^x (eqs. 18-19)")
      ("case.max_cases", po::value(&p.max_cases)->default_value(p.max_cases),
       "memory bound (1 to 100000000); once reached no case is added and the refusals are counted")
      ("case.search", choice(p.search, parse_neighbour_search, [](NeighbourSearch n) { return to_string(n); }, "case.search"),
       "grid: uniform grid over the state variables | brute: scan the whole memory (same results, slower)");
}

}  // namespace rli
