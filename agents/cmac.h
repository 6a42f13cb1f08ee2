#pragma once
/// \file
/// CMAC over the joint state-action space (section 3.3.2, eqs.\ 9-12).
///
/// Tilings are data: groups of tilings, each group listing the variables it
/// covers, its number of tilings and the intervals per variable (Table 1:
/// "12:p,v,a;12:p,v;6:p;6:v", 12 intervals). Within a group of N tilings,
/// tiling k is displaced by k/N of a tile along every variable (`uniform`
/// offsets, the default) or by k(2i+1)/N along variable i (`asymmetric`,
/// Sutton's tiles); a variable of I intervals thus needs I+1 tiles, or I
/// when a periodic variable is tiled cyclically (doc/DECISIONS.md).
/// Weights live in one contiguous array, densely indexed, or hashed into
/// `memory_size` entries for layouts too large to store.
///
/// Q(x, u) = sum of the weights of the one active tile per tiling (eq. 10),
/// summed in a fixed order: tilings without an action variable first, then
/// the others. The one-step search exploits that order: the action-free
/// tilings are summed once per state and only the action tilings are looked
/// up per candidate action, with the candidates' action tile offsets
/// precomputed (they are the same every step).
/// Traces are replacing (eq. 12): e = 1/|F| on the active tiles.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "agents/active_traces.h"
#include "rlinterface/variable_range.h"

namespace rli {

/// A group of tilings over the same variables (one term of Table 1's
/// "12:p,v,a;12:p,v;6:p;6:v").
struct TilingGroup {
  /// Number of tilings in the group, each displaced by a fraction of a tile.
  int tilings = 1;
  std::vector<std::size_t> variables;  ///< indices into the state-action point
  std::vector<int> intervals;          ///< one per variable
};

/// How the tilings of a group are displaced: k/N of a tile along every
/// variable (`uniform`), or k(2i+1)/N along variable i (`asymmetric`, Sutton's tiles).
enum class TileOffsets { uniform, asymmetric };

/// The CMAC's tilings and memory (section 3.3.2, Tables 1 and 4).
struct CmacParameters {
  /// The tilings; empty: Table 1's layout over the space (paper_layout below)
  /// with `intervals` intervals per variable.
  std::vector<TilingGroup> groups;
  int intervals = 12;             ///< intervals per variable of the default layout (Tables 1, 4)
  /// How the tilings of each group are displaced.
  TileOffsets offsets = TileOffsets::uniform;
  std::size_t memory_size = 0;    ///< 0: one weight per tile; > 0: hash tiles into this many weights
  bool wrap_periodic = true;      ///< tile periodic variables cyclically (the pendulum's angle; the configs' reading)
  /// Every weight's value before learning.
  double initial_weight = 0.0;

  /// Table 1's layout, generalised: `tilings` tilings over every variable,
  /// as many over the state variables, and tilings/2 over each state variable
  /// alone (12:p,v,a;12:p,v;6:p;6:v for the double integrator).
  static std::vector<TilingGroup> paper_layout(std::size_t state_size, std::size_t action_size, int intervals = 12,
                                               int tilings = 12);
};

class StateActionSpace;

/// The CMAC approximator over the joint state-action space (section 3.3.2,
/// eqs.\ 9-12; see cmac.h for the tilings and the fast one-step search).
class Cmac {
 public:
  /// The parameters type, for generic code (SarsaAgent's constructor).
  using Parameters = CmacParameters;
  /// `ranges`: every variable of the point (state variables, then action
  /// variables), in the coordinates the CMAC sees (after skewing).
  /// `candidates`: the action part of each candidate point of the one-step
  /// search, row after row (candidates.size() = count * action variables).
  Cmac(CmacParameters parameters, std::vector<VariableRange> ranges, std::size_t state_size,
       std::vector<double> candidates);
  /// Over a state-action space: its skewed ranges and candidates, and Table
  /// 1's layout when parameters.groups is empty.
  Cmac(CmacParameters parameters, const StateActionSpace& space);

  /// Number of tilings, |F| (one active tile each).
  std::size_t num_tilings() const { return state_tilings_.size() + action_tilings_.size(); }
  /// Number of weights: the tiles of every tiling, or memory_size when hashed.
  std::size_t num_weights() const { return weights_.size(); }
  /// Number of candidate actions of the one-step search.
  std::size_t num_candidates() const { return num_candidates_; }
  /// Variables per state-action point: the state variables, then the action variables.
  std::size_t point_size() const { return ranges_.size(); }

  /// Q at a state-action point (eq. 10).
  double value(const double* point) const;
  /// Q at every candidate action for this state (the fast one-step search).
  void evaluate_candidates(const double* state, double* q);
  /// The same by evaluating value() per candidate (reference for tests).
  void evaluate_candidates_naive(const double* state, double* q) const;
  /// The active tile of every tiling, in summation order.
  void active_tiles(const double* point, std::uint32_t* tiles) const;

  // Learning (eqs. 11-12).
  /// Clears the eligibility traces (the start of a trial).
  void begin_trial() { traces_.clear(); }
  /// e <- gamma lambda e, then e = 1/|F| on F(point) (replacing traces).
  void visit(const double* point, double decay, double cutoff);
  /// The same for candidate c at the state of the last evaluate_candidates()
  /// call, reusing the tiles that search computed.
  void visit_candidate(std::size_t c, double decay, double cutoff);
  /// Q at the last visited point with the current weights: the same sum as
  /// value(point), from the tiles the visit stored.
  double visited_value() const {
    double q = 0.0;
    for (std::uint32_t f : visited_tiles_) q += weights_[f];
    return q;
  }
  /// w <- w + step e, step = alpha delta.
  void update(double step) { traces_.add_to(weights_, step); }
  /// update(step), then the decay a visit starts with (FusesTraceDecay,
  /// approximator.h): one pass over the traces.
  void update_and_decay(double step, double decay, double cutoff) {
    traces_.add_to_and_decay(weights_, step, decay, cutoff);
  }
  /// visit() after update_and_decay(): the replacing traces only.
  void visit_decayed(const double* point);
  /// visit_candidate() after update_and_decay(): the replacing traces only.
  void visit_candidate_decayed(std::size_t c);
  /// The state's skewing changed (the adaptive skewing; ResamplesStates,
  /// approximator.h): every tile of a tiling over state variables takes the
  /// weight of the tile of the same tiling that held its centre's raw state
  /// before; g maps a state (point_size() values, the state part read and
  /// written) from the new coordinates to the old. Tilings over the action
  /// alone keep their weights. Traces are left to begin_trial().
  void resample_states(const std::function<void(double*)>& g);

  /// The weights, one per tile (or hash slot).
  std::vector<double>& weights() { return weights_; }
  /// The weights, one per tile (or hash slot).
  const std::vector<double>& weights() const { return weights_; }
  /// The current eligibility traces.
  const ActiveTraces& traces() const { return traces_; }
  /// The parameters it was built with.
  const CmacParameters& parameters() const { return parameters_; }
  std::size_t num_cases() const { return 0; }  ///< a CMAC's memory does not grow

  /// The learned weights (agents/learned_state.h); load() checks the size.
  void save(std::ostream& out) const;
  /// Replaces the weights with a block save() wrote; throws std::runtime_error
  /// when the block is malformed or of another size.
  void load(std::istream& in);

 private:
  struct Axis {
    std::size_t variable;
    double lo, scale, offset;  ///< coordinate = floor((x - lo) * scale + offset)
    std::int64_t tiles;
    std::uint64_t stride;
    bool periodic;
  };
  struct Tiling {
    std::uint64_t base;      ///< first key of this tiling
    std::vector<Axis> axes;  ///< state axes first, then action axes
    std::size_t state_axes = 0;
  };

  std::uint64_t key(const Tiling& t, const double* point, std::size_t first_axis, std::size_t end_axis) const;
  std::uint32_t index(std::uint64_t key) const {
    return parameters_.memory_size == 0 ? static_cast<std::uint32_t>(key) : hashed_index(key);
  }
  std::uint32_t hashed_index(std::uint64_t key) const;
  void set_visited_traces();  ///< e = 1/|F| on the visited tiles (eq. 12)

  /// The tile coordinate of x on one axis: floor((x - lo) * scale + offset),
  /// clamped to the axis (or wrapped when periodic). Inline, with an integer
  /// floor, because it runs about 200 times per decision step.
  static std::int64_t coordinate(const Axis& a, double x) {
    double z = (x - a.lo) * a.scale + a.offset;
    const double top = static_cast<double>(a.tiles) + 1.0;
    z = z < -1.0 ? -1.0 : (z > top ? top : z);  // also keeps extreme inputs defined
    if (z != z) z = 0.0;                        // NaN
    auto c = static_cast<std::int64_t>(z);      // truncation toward zero ...
    if (static_cast<double>(c) > z) --c;        // ... made a floor
    if (a.periodic) {
      // c mod tiles for c in [-1, tiles + 1], without a division (a 64-bit
      // idiv costs tens of cycles, and a periodic axis is in most pendulum tilings).
      if (c < 0) return c + a.tiles;
      if (c >= a.tiles) {
        c -= a.tiles;
        if (c >= a.tiles) c -= a.tiles;  // only when tiles == 1
      }
      return c;
    }
    return c < 0 ? 0 : (c >= a.tiles ? a.tiles - 1 : c);
  }

  CmacParameters parameters_;
  std::vector<VariableRange> ranges_;
  std::size_t state_size_;
  std::size_t num_candidates_;
  std::vector<Tiling> state_tilings_;   ///< no action variable
  std::vector<Tiling> action_tilings_;  ///< at least one action variable
  std::vector<std::uint64_t> candidate_keys_;  ///< [candidate][action tiling]
  std::vector<double> naive_candidates_;       ///< the candidates' actions, for the naive path
  std::vector<double> weights_;
  ActiveTraces traces_;
  double trace_value_;  ///< 1 / |F|
  std::vector<std::uint64_t> scratch_keys_;        ///< last search: state part of each action tiling's key
  std::vector<std::uint32_t> search_state_tiles_;  ///< last search: tiles of the action-free tilings
  std::vector<std::uint32_t> visited_tiles_;               ///< F(x, u) of the last visit, in summation order
};

}  // namespace rli
