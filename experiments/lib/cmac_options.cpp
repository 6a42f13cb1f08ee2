#include "experiments/lib/cmac_options.h"

#include <algorithm>
#include <stdexcept>

#include "experiments/lib/text.h"

namespace rli {

namespace {

int parse_positive(const std::string& text, const std::string& what) {
  const auto v = text::parse_integer(text, 1, 100000);
  if (!v)
    throw std::invalid_argument("cmac.tilings: " + what + " = '" + text +
                                "' is not accepted; accepted: an integer from 1 to 100000");
  return static_cast<int>(*v);
}

}  // namespace

std::vector<TilingGroup> parse_tiling_groups(const std::string& spec, const std::vector<std::string>& names,
                                             int intervals) {
  if (intervals < 1) throw std::invalid_argument("cmac.intervals must be >= 1");
  std::vector<TilingGroup> groups;
  for (const std::string& g : text::split(spec, ';')) {
    if (g.empty()) continue;
    const auto colon = g.find(':');
    if (colon == std::string::npos)
      throw std::invalid_argument("cmac.tilings: group '" + g + "' must read COUNT:VAR,VAR,...");
    TilingGroup group;
    group.tilings = parse_positive(g.substr(0, colon), "the number of tilings");
    for (const std::string& v : text::split(g.substr(colon + 1), ',')) {
      std::string name = v;
      int n = intervals;
      if (const auto slash = v.find('/'); slash != std::string::npos) {
        name = v.substr(0, slash);
        n = parse_positive(v.substr(slash + 1), "the intervals of '" + name + "'");
      }
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) {
        std::string known;
        for (const auto& k : names) known += (known.empty() ? "" : ", ") + k;
        throw std::invalid_argument("cmac.tilings: no variable '" + name + "' (variables: " + known + ")");
      }
      const auto idx = static_cast<std::size_t>(it - names.begin());
      if (std::find(group.variables.begin(), group.variables.end(), idx) != group.variables.end())
        throw std::invalid_argument("cmac.tilings: variable '" + name + "' twice in group '" + g + "'");
      group.variables.push_back(idx);
      group.intervals.push_back(n);
    }
    if (group.variables.empty()) throw std::invalid_argument("cmac.tilings: group '" + g + "' lists no variable");
    groups.push_back(std::move(group));
  }
  if (groups.empty()) throw std::invalid_argument("cmac.tilings: no tiling group given");
  return groups;
}

void CmacOptions::validate() const {
  if (intervals < 1 || intervals > 100000)
    throw std::invalid_argument("intervals = " + std::to_string(intervals) + " is not accepted; accepted: 1 to 100000");
}

void add_cmac_options(OptionGroup& o, CmacOptions& c) {
  o.add("tilings", c.tilings,
        "tiling groups COUNT:VAR,VAR,...;... (VAR/N sets N intervals); empty: Table 1's 12:x1,x2,u;12:x1,x2;6:x1;6:x2 "
        "(generalised: 12 tilings over every variable, 12 over the state, 6 over each state variable)");
  o.add("intervals", c.intervals, "intervals per variable (>= 1)");
  o.add_choice("offsets", c.offsets, {{"uniform", TileOffsets::uniform}, {"asymmetric", TileOffsets::asymmetric}},
               "uniform: tiling k of N displaced k/N of a tile on every variable | asymmetric: k(2i+1)/N on variable i");
  o.add("memory_size", c.memory_size, "0: one weight per tile | > 0: hash tiles into this many weights");
  o.add("wrap_periodic", c.wrap_periodic, "tile periodic variables (the pendulum's angle) cyclically");
}

CmacParameters cmac_parameters(const CmacOptions& o, const StateActionSpace& space) {
  CmacParameters p;
  p.intervals = o.intervals;
  if (!o.tilings.empty()) {
    std::vector<std::string> names;
    for (const auto& v : space.ranges()) names.push_back(v.name);
    p.groups = parse_tiling_groups(o.tilings, names, o.intervals);
  }
  p.offsets = o.offsets;
  p.memory_size = o.memory_size;
  p.wrap_periodic = o.wrap_periodic;
  return p;
}

}  // namespace rli
