#include "agents/cmac.h"

#include "agents/learned_state.h"
#include "agents/mix64.h"
#include "agents/state_action_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rli {

std::vector<TilingGroup> CmacParameters::paper_layout(std::size_t state_size, std::size_t action_size, int intervals,
                                                     int tilings) {
  if (intervals < 1) throw std::invalid_argument("intervals must be >= 1");
  if (tilings < 2) throw std::invalid_argument("tilings must be >= 2");
  std::vector<std::size_t> all(state_size + action_size), state(state_size);
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  for (std::size_t i = 0; i < state_size; ++i) state[i] = i;
  std::vector<TilingGroup> groups;
  groups.push_back({tilings, all, std::vector<int>(all.size(), intervals)});
  groups.push_back({tilings, state, std::vector<int>(state.size(), intervals)});
  for (std::size_t i = 0; i < state_size; ++i) groups.push_back({tilings / 2, {i}, {intervals}});
  return groups;
}

namespace {

CmacParameters with_layout(CmacParameters p, const StateActionSpace& space) {
  if (p.groups.empty()) p.groups = CmacParameters::paper_layout(space.state_size(), 1, p.intervals);
  return p;
}

}  // namespace

Cmac::Cmac(CmacParameters parameters, const StateActionSpace& space)
    : Cmac(with_layout(std::move(parameters), space), space.skewed_ranges(), space.state_size(),
           space.skewed_candidates()) {}

Cmac::Cmac(CmacParameters parameters, std::vector<VariableRange> ranges, std::size_t state_size,
           std::vector<double> candidates)
    : parameters_(std::move(parameters)), ranges_(std::move(ranges)), state_size_(state_size) {
  if (state_size_ > ranges_.size()) throw std::invalid_argument("cmac: state_size exceeds the number of variables");
  const std::size_t action_size = ranges_.size() - state_size_;
  if (action_size == 0) throw std::invalid_argument("cmac: the point needs at least one action variable");
  if (candidates.size() % action_size != 0) throw std::invalid_argument("cmac: candidate list has the wrong size");
  num_candidates_ = candidates.size() / action_size;
  for (const auto& r : ranges_)
    if (!(r.lo < r.hi)) throw std::invalid_argument("cmac: range of '" + r.name + "' is empty");

  std::uint64_t next_key = 0;
  std::size_t tiling_count = 0;
  for (const TilingGroup& g : parameters_.groups) {
    if (g.tilings < 1 || g.variables.size() != g.intervals.size() || g.variables.empty())
      throw std::invalid_argument("cmac: malformed tiling group");
    bool has_action = false;
    for (std::size_t v : g.variables) {
      if (v >= ranges_.size()) throw std::invalid_argument("cmac: a tiling names a variable that does not exist");
      has_action = has_action || v >= state_size_;
    }
    for (int k = 0; k < g.tilings; ++k) {
      Tiling t;
      t.base = next_key;
      std::uint64_t stride = 1;
      // State axes first so a tiling's key splits into state + action parts.
      for (int pass = 0; pass < 2; ++pass)
        for (std::size_t j = 0; j < g.variables.size(); ++j) {
          const std::size_t v = g.variables[j];
          if ((pass == 0) != (v < state_size_)) continue;
          const VariableRange& r = ranges_[v];
          Axis a;
          a.variable = v;
          a.lo = r.lo;
          a.scale = g.intervals[j] / (r.hi - r.lo);
          a.periodic = r.periodic && parameters_.wrap_periodic;
          a.tiles = g.intervals[j] + (a.periodic ? 0 : 1);
          double offset = static_cast<double>(k) / g.tilings;
          if (parameters_.offsets == TileOffsets::asymmetric)
            offset = std::fmod(static_cast<double>(k) * (2.0 * static_cast<double>(j) + 1.0) / g.tilings, 1.0);
          a.offset = offset;
          a.stride = stride;
          if (stride > std::numeric_limits<std::uint64_t>::max() / static_cast<std::uint64_t>(a.tiles))
            throw std::invalid_argument("cmac: tiling too large");
          stride *= static_cast<std::uint64_t>(a.tiles);
          t.axes.push_back(a);
          if (pass == 0) ++t.state_axes;
        }
      next_key += stride;
      ++tiling_count;
      (has_action ? action_tilings_ : state_tilings_).push_back(std::move(t));
    }
  }
  if (tiling_count == 0) throw std::invalid_argument("cmac: no tilings");
  if (parameters_.memory_size == 0) {
    if (next_key > std::numeric_limits<std::uint32_t>::max() / 2)
      throw std::invalid_argument("cmac: " + std::to_string(next_key) +
                                  " tiles do not fit in memory; set memory_size to hash them");
    weights_.assign(next_key, parameters_.initial_weight);
  } else {
    if (parameters_.memory_size > std::numeric_limits<std::uint32_t>::max() / 2)
      throw std::invalid_argument("cmac: memory_size must be < 2^31");
    weights_.assign(parameters_.memory_size, parameters_.initial_weight);
  }
  traces_.resize(weights_.size());
  trace_value_ = 1.0 / static_cast<double>(tiling_count);  // eq. 12, footnote 4: |F| = N
  scratch_keys_.resize(action_tilings_.size());
  search_state_tiles_.resize(state_tilings_.size());
  visited_tiles_.resize(tiling_count);

  naive_candidates_ = candidates;
  // Precompute the action part of every action tiling's key per candidate.
  candidate_keys_.resize(action_tilings_.size() * num_candidates_);
  std::vector<double> point(ranges_.size(), 0.0);
  for (std::size_t c = 0; c < num_candidates_; ++c) {
    std::copy_n(candidates.begin() + static_cast<std::ptrdiff_t>(c * action_size), action_size,
                point.begin() + static_cast<std::ptrdiff_t>(state_size_));
    for (std::size_t t = 0; t < action_tilings_.size(); ++t) {
      const Tiling& tl = action_tilings_[t];
      candidate_keys_[c * action_tilings_.size() + t] = key(tl, point.data(), tl.state_axes, tl.axes.size());
    }
  }
}

std::uint64_t Cmac::key(const Tiling& t, const double* point, std::size_t first_axis, std::size_t end_axis) const {
  std::uint64_t k = 0;
  for (std::size_t i = first_axis; i < end_axis; ++i) {
    const Axis& a = t.axes[i];
    k += static_cast<std::uint64_t>(coordinate(a, point[a.variable])) * a.stride;
  }
  return k;
}

// Nearest-tile resampling, tiling by tiling: a tile's centre in the new
// coordinates, z = c + 1/2 on each axis of coordinate = floor((x - lo) scale +
// offset), is x = lo + (c + 1/2 - offset) / scale; its state part goes back
// to the old coordinates through g, and the old tile holding it gives the
// weight. Q(x, u) = sum over tilings (eq. 10) then keeps its value at each
// raw state up to a tile's resolution.
void Cmac::resample_states(const std::function<void(double*)>& g) {
  const std::vector<double> old = weights_;
  std::vector<double> point(ranges_.size());
  for (std::size_t k = 0; k < ranges_.size(); ++k) point[k] = 0.5 * (ranges_[k].lo + ranges_[k].hi);
  std::vector<std::int64_t> c;
  for (const auto* tilings : {&state_tilings_, &action_tilings_})
    for (const Tiling& t : *tilings) {
      if (t.state_axes == 0) continue;
      const std::size_t D = t.axes.size();
      c.assign(D, 0);
      for (;;) {
        std::uint64_t new_key = 0;
        for (std::size_t i = 0; i < D; ++i) {
          const Axis& a = t.axes[i];
          new_key += static_cast<std::uint64_t>(c[i]) * a.stride;
          double x = a.lo + (static_cast<double>(c[i]) + 0.5 - a.offset) / a.scale;
          if (a.periodic) {  // the centre of a tile across the wrap, taken inside the period
            const double period = static_cast<double>(a.tiles) / a.scale;
            x = a.lo + std::fmod(x - a.lo + period, period);
          }
          point[a.variable] = x;
        }
        g(point.data());
        std::uint64_t old_key = 0;
        for (std::size_t i = 0; i < D; ++i) {
          const Axis& a = t.axes[i];
          const std::int64_t oc = i < t.state_axes ? coordinate(a, point[a.variable]) : c[i];
          old_key += static_cast<std::uint64_t>(oc) * a.stride;
        }
        weights_[index(t.base + new_key)] = old[index(t.base + old_key)];
        std::size_t i = 0;
        while (i < D && ++c[i] == t.axes[i].tiles) c[i++] = 0;
        if (i == D) break;
      }
    }
}

std::uint32_t Cmac::hashed_index(std::uint64_t key) const {
  return static_cast<std::uint32_t>(mix64(key) % parameters_.memory_size);
}

void Cmac::active_tiles(const double* point, std::uint32_t* tiles) const {
  std::size_t n = 0;
  for (const Tiling& t : state_tilings_) tiles[n++] = index(t.base + key(t, point, 0, t.axes.size()));
  for (const Tiling& t : action_tilings_) tiles[n++] = index(t.base + key(t, point, 0, t.axes.size()));
}

double Cmac::value(const double* point) const {
  double q = 0.0;
  for (const Tiling& t : state_tilings_) q += weights_[index(t.base + key(t, point, 0, t.axes.size()))];
  for (const Tiling& t : action_tilings_) q += weights_[index(t.base + key(t, point, 0, t.axes.size()))];
  return q;
}

void Cmac::evaluate_candidates(const double* state, double* q) {
  double partial = 0.0;
  for (std::size_t i = 0; i < state_tilings_.size(); ++i) {
    const Tiling& t = state_tilings_[i];
    search_state_tiles_[i] = index(t.base + key(t, state, 0, t.axes.size()));
    partial += weights_[search_state_tiles_[i]];
  }
  for (std::size_t t = 0; t < action_tilings_.size(); ++t) {
    const Tiling& tl = action_tilings_[t];
    scratch_keys_[t] = tl.base + key(tl, state, 0, tl.state_axes);
  }
  // Candidate by candidate, its sum in a register; the same summation order
  // as value(): the state tilings' partial sum, then tiling by tiling.
  const std::size_t T = action_tilings_.size();
  const std::uint64_t* s = scratch_keys_.data();
  const double* w = weights_.data();
  for (std::size_t c = 0; c < num_candidates_; ++c) {
    const std::uint64_t* ck = &candidate_keys_[c * T];
    double sum = partial;
    if (parameters_.memory_size == 0) {
      for (std::size_t t = 0; t < T; ++t) sum += w[s[t] + ck[t]];
    } else {
      for (std::size_t t = 0; t < T; ++t) sum += w[hashed_index(s[t] + ck[t])];
    }
    q[c] = sum;
  }
}

void Cmac::evaluate_candidates_naive(const double* state, double* q) const {
  std::vector<double> point(state, state + state_size_);
  point.resize(ranges_.size());
  for (std::size_t c = 0; c < num_candidates_; ++c) {
    std::copy_n(naive_candidates_.begin() + static_cast<std::ptrdiff_t>(c * (ranges_.size() - state_size_)),
                ranges_.size() - state_size_, point.begin() + static_cast<std::ptrdiff_t>(state_size_));
    q[c] = value(point.data());
  }
}

void Cmac::save(std::ostream& out) const {
  out << "cmac " << weights_.size() << '\n';
  learned_state::write_values(out, weights_);
}

void Cmac::load(std::istream& in) {
  const auto n = learned_state::read_header(in, "cmac", 1);
  if (n[0] != weights_.size())
    throw std::runtime_error("agent file: the CMAC has " + std::to_string(n[0]) + " weights, this configuration " +
                             std::to_string(weights_.size()));
  weights_ = learned_state::read_values(in, n[0], "the CMAC weights");
  traces_.clear();
}

void Cmac::set_visited_traces() {
  for (std::uint32_t f : visited_tiles_) traces_.replace(f, trace_value_);
}

void Cmac::visit(const double* point, double decay, double cutoff) {
  traces_.decay(decay, cutoff);
  visit_decayed(point);
}

void Cmac::visit_decayed(const double* point) {
  active_tiles(point, visited_tiles_.data());
  set_visited_traces();
}

void Cmac::visit_candidate(std::size_t c, double decay, double cutoff) {
  traces_.decay(decay, cutoff);
  visit_candidate_decayed(c);
}

void Cmac::visit_candidate_decayed(std::size_t c) {
  std::size_t n = 0;
  for (std::uint32_t f : search_state_tiles_) visited_tiles_[n++] = f;
  for (std::size_t t = 0; t < action_tilings_.size(); ++t)
    visited_tiles_[n++] = index(scratch_keys_[t] + candidate_keys_[c * action_tilings_.size() + t]);
  set_visited_traces();
}

}  // namespace rli
