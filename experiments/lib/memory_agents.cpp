#include "experiments/lib/memory_agents.h"

#include "experiments/lib/cli.h"
#include "experiments/lib/text.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rli {

namespace {

// The names of an enumeration's values, as the agents' to_string writes them.
template <class E, class... More>
std::vector<std::pair<std::string, E>> names(E first, More... more) {
  return {{to_string(first), first}, {to_string(more), more}...};
}

const auto kKernels = names(KernelForm::exp_d2_tau2, KernelForm::exp_d2_tau);
const auto kThresholds = names(ThresholdMode::distance, ThresholdMode::squared);
const auto kScalings = names(DistanceScaling::raw, DistanceScaling::range);
const auto kNewCaseValues = names(NewCaseValue::zero, NewCaseValue::estimate);
const auto kAdditions = names(CaseAddition::before, CaseAddition::after);
const auto kSearches = names(NeighbourSearch::grid, NeighbourSearch::brute);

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

void add_instance_based_options(OptionGroup& o, InstanceBasedParameters& p) {
  o.add("tau_d", p.tau_d,
        "density threshold: a case is added at the visited state-action point when its nearest case is farther "
        "than tau_d (> 0; Table 2: 0.06)");
  o.add("tau_k", p.tau_k,
        "smoothing parameter: the cases within tau_k are the neighbours (eq. 13) and tau_k is the kernel's width "
        "(> 0; Table 2: 0.06)");
  o.add_choice("kernel", p.kernel, kKernels,
               "exp_d2_tau2: K(d) = exp(-d^2/tau_k^2) (section 3.3.3) | exp_d2_tau: K(d) = exp(-d^2/tau_k) (Table 2)");
  o.add_choice("threshold", p.threshold, kThresholds,
               "distance: neighbours d <= tau_k, a new case when d_min > tau_d | squared: the same with d^2 in place of d");
  o.add_choice("scaling", p.scaling, kScalings,
               "raw: Euclidean distance on the (skewed) variables | range: each variable divided by its range's "
               "half-width");
  o.add("wrap_periodic", p.wrap_periodic,
        "true: differences of periodic variables (the pendulum's angle) by the shorter way round");
  o.add_choice("initial_value", p.initial_value, kNewCaseValues,
               "a new case's Q: zero | estimate (the current estimate at its position, eq. 14)");
  o.add_choice("addition", p.addition, kAdditions,
               "before: a new case is among the neighbours whose traces the visit sets (eq. 16) | after: it starts "
               "with no trace");
  o.add("max_cases", p.max_cases,
        "memory bound (1 to 100000000); once reached no case is added and the refusals are counted");
  o.add_choice("search", p.search, kSearches,
               "grid: uniform grid over the state variables | brute: scan the whole memory (same results, slower)");
}

void add_case_based_options(OptionGroup& o, CaseBasedParameters& p) {
  o.add("tau_d", p.tau_d,
        "density threshold on the state distance d^x: a case is added when the nearest case's d^x > tau_d "
        "(> 0; Table 3: 0.075; pendulum: 0.05 in the text, 0.06 in Table 5)");
  o.add("tau_kx", p.tau_kx,
        "state smoothing parameter: neighbours d^x <= tau_kx (eq. 17), width of K^x (> 0; Table 3: 0.085; "
        "Table 5: 0.05)");
  o.add("tau_ku", p.tau_ku, "action smoothing parameter: width of K^u (> 0; Tables 3, 5: 0.2)");
  o.add("rho", p.rho, "blend between a case's state value and its action values, eq. 18 ([0, 1]; Tables 3, 5: 0.6)");
  o.add("actions", p.actions, "actions per case (1 to 1000; Tables 3, 5: 6)");
  o.add_choice("action_placement", p.action_placement,
               names(ActionPlacement::endpoints, ActionPlacement::midpoints),
               "endpoints: N actions evenly spaced from a_min to a_max inclusive | midpoints: a_min + (j + 1/2)"
               "(a_max - a_min)/N");
  o.add_choice("action_spacing", p.action_spacing, names(ActionSpacing::skewed, ActionSpacing::raw),
               "skewed: the case actions evenly spaced in skewed coordinates | raw: evenly spaced in the raw action, "
               "then skewed");
  o.add_choice("metric", metric_to_string(p.metric), [&p](const std::string& s) { p.metric = parse_metric(s); },
               "the matrix M of d^x = sqrt(dx^T M^T M dx), row by row (state x state entries, non-singular; Tables "
               "3, 5: 1,1,-1.75,1.75) | identity: Euclidean");
  o.add_choice("kernel", p.kernel, kKernels,
               "for K^x and K^u: exp_d2_tau2: exp(-d^2/tau^2) (section 3.3.3, Tables 3, 5) | exp_d2_tau: "
               "exp(-d^2/tau)");
  o.add_choice("threshold", p.threshold, kThresholds,
               "distance: neighbours d^x <= tau_kx, a new case when d^x_min > tau_d | squared: the same with (d^x)^2");
  o.add_choice("scaling", p.scaling, kScalings,
               "raw: distances on the (skewed) variables | range: each variable divided by its range's half-width "
               "first");
  o.add("wrap_periodic", p.wrap_periodic,
        "true: differences of periodic variables (the pendulum's angle) by the shorter way round");
  o.add_choice("initial_value", p.initial_value, kNewCaseValues,
               "a new case's values: zero | estimate (Q_i and Q_ij such that the case alone predicts the current "
               "estimate)");
  o.add_choice("addition", p.addition, kAdditions,
               "before: a new case is among the neighbours whose traces the visit sets (eqs. 22, 23) | after: no "
               "trace");
  o.add_choice("action_trace", p.action_trace, names(ActionTrace::printed, ActionTrace::gradient),
               "printed: e_ij = rho K^u/sum K^u (eq. 23 as printed) | gradient: times the case's K^x/sum K^x "
               "(eqs. 18-19)");
  o.add("max_cases", p.max_cases,
        "memory bound (1 to 100000000); once reached no case is added and the refusals are counted");
  o.add_choice("search", p.search, kSearches,
               "grid: uniform grid over the state variables | brute: scan the whole memory (same results, slower)");
}

}  // namespace rli
