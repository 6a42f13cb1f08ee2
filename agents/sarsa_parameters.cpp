#include <cmath>
#include <stdexcept>
#include <string>

#include "agents/sarsa_agent.h"
#include "rlinterface/format_number.h"

namespace rli {

void SarsaParameters::validate() const {
  auto bad = [](const std::string& name, double v, const std::string& range) {
    throw std::invalid_argument(name + " = " + format_number(v) + " is out of range; accepted: " + range);
  };
  if (!(alpha > 0.0) || !std::isfinite(alpha)) bad("alpha", alpha, "alpha > 0");
  if (!(gamma >= 0.0 && gamma <= 1.0)) bad("gamma", gamma, "[0, 1]");
  if (!(lambda >= 0.0 && lambda <= 1.0)) bad("lambda", lambda, "[0, 1]");
  if (!(epsilon >= 0.0 && epsilon <= 1.0)) bad("epsilon", epsilon, "[0, 1]");
  if (!(trace_cutoff >= 0.0 && trace_cutoff < 1.0)) bad("trace_cutoff", trace_cutoff, "[0, 1)");
}

}  // namespace rli
