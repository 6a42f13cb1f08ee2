#pragma once
// The experiment layer's side of the memory-based approximators (section
// 3.3.3, Tables 2, 3 and 5): INI/command-line options bound to their
// parameter structs.
//
// Used by their registrations (builtin_registrations.cpp): the options are
// added to the group of the approximator's section. A bad value of an
// enumerated option ("instance.kernel", ...) throws std::invalid_argument
// naming the option and the accepted values.

#include <cstddef>

#include "agents/case_based.h"
#include "agents/instance_based.h"

#include "experiments/lib/options.h"

namespace rli {

// Options instance.tau_d, instance.tau_k, instance.kernel, instance.threshold,
// instance.scaling, instance.wrap_periodic, instance.initial_value,
// instance.addition, instance.max_cases, instance.search, bound to `p`
// (which must outlive the parse).
void add_instance_based_options(OptionGroup& o, InstanceBasedParameters& p);

// Options case.tau_d, case.tau_kx, case.tau_ku, case.rho, case.actions,
// case.action_placement, case.action_spacing, case.metric, case.kernel,
// case.threshold, case.scaling, case.wrap_periodic, case.initial_value,
// case.addition, case.action_trace, case.max_cases, case.search.
void add_case_based_options(OptionGroup& o, CaseBasedParameters& p);

// "1,1,-1.75,1.75" -> {1, 1, -1.75, 1.75}; "identity" or "" -> {} (the
// Euclidean distance). Throws std::invalid_argument naming case.metric.
std::vector<double> parse_metric(const std::string& text);
std::string metric_to_string(const std::vector<double>& m);

}  // namespace rli
