#pragma once
// The CMAC's options (section 3.3.2, Tables 1 and 4; INI section [cmac]) and
// the text of its tiling layout, turned into the typed CmacParameters once
// the environment's variable names are known.

#include <cstddef>
#include <string>
#include <vector>

#include "agents/cmac.h"
#include "agents/state_action_space.h"
#include "experiments/lib/options.h"

namespace rli {

struct CmacOptions {
  std::string tilings;  // COUNT:VAR,VAR,...;... (VAR/N: N intervals); empty: Table 1's layout
  int intervals = 12;   // intervals per variable unless a group says VAR/N
  TileOffsets offsets = TileOffsets::uniform;
  std::size_t memory_size = 0;  // 0: one weight per tile; > 0: hash tiles into this many weights
  bool wrap_periodic = true;    // tile periodic variables cyclically (the configs' reading for the pendulum)
  void validate() const;        // throws std::invalid_argument naming the option
};

void add_cmac_options(OptionGroup& options, CmacOptions& o);

// The CMAC parameters over `space`: the tilings parsed against its variable
// names. Throws std::invalid_argument naming cmac.tilings on a bad layout.
CmacParameters cmac_parameters(const CmacOptions& o, const StateActionSpace& space);

// Parses "12:p,v,a;12:p,v;6:p;6:v" against variable names; every variable
// gets `intervals` intervals unless written "p/10". Throws on bad input.
std::vector<TilingGroup> parse_tiling_groups(const std::string& spec, const std::vector<std::string>& names,
                                             int intervals);

}  // namespace rli
