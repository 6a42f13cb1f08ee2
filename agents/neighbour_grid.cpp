#include "agents/neighbour_grid.h"

#include "agents/mix64.h"
#include "rlinterface/format_number.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rli {

namespace {

// Cells are a hair wider than the radius so that rounding in floor(x / w)
// cannot put two points at distance exactly R two cells apart.
constexpr double kWidthMargin = 1.0 + 1e-9;
constexpr double kCoordinateLimit = 1073741824.0;  // 2^30: cell coordinates fit in int32
constexpr std::size_t kInitialCapacity = 64;       // hash slots, a power of two

}  // namespace

NeighbourGrid::NeighbourGrid(double radius, std::vector<GridAxis> axes) : radius_(radius) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw std::invalid_argument("neighbour grid: the search radius must be > 0 (got " + format_number(radius) + ")");
  if (axes.empty() || axes.size() > kMaxDimensions)
    throw std::invalid_argument("neighbour grid: 1 to " + std::to_string(kMaxDimensions) + " dimensions");
  const double width = radius * kWidthMargin;
  for (const GridAxis& g : axes) {
    Axis a{};
    a.periodic = g.periodic;
    a.lo = g.lo;
    if (g.periodic) {
      if (!(g.period > 0.0) || !std::isfinite(g.period))
        throw std::invalid_argument("neighbour grid: a periodic axis needs a period > 0");
      a.cells = static_cast<std::int64_t>(std::floor(g.period / width));
      if (a.cells < 1) a.cells = 1;
      if (static_cast<double>(a.cells) > kCoordinateLimit)
        throw std::invalid_argument("neighbour grid: too many cells along a periodic axis");
      a.inverse_width = static_cast<double>(a.cells) / g.period;  // width = period / cells >= radius
    } else {
      a.cells = 0;
      a.inverse_width = 1.0 / width;
    }
    axes_.push_back(a);
  }
  head_.assign(kInitialCapacity, kNone);
  keys_.assign(kInitialCapacity * axes_.size(), 0);
  mask_ = kInitialCapacity - 1;
}

std::int64_t NeighbourGrid::coordinate(std::size_t k, double x) const {
  const Axis& a = axes_[k];
  double z = (x - a.lo) * a.inverse_width;
  // Clamp (NaN included) so the conversion is defined; far-away points
  // then share border cells, which only adds candidates.
  if (!(z > -kCoordinateLimit)) z = -kCoordinateLimit;
  if (!(z < kCoordinateLimit)) z = kCoordinateLimit;
  auto c = static_cast<std::int64_t>(std::floor(z));
  if (a.periodic) {
    c %= a.cells;
    if (c < 0) c += a.cells;
  }
  return c;
}

std::uint64_t NeighbourGrid::hash(const std::int64_t* cell) const {
  std::uint64_t h = 0x9E3779B97F4A7C15ULL;
  for (std::size_t k = 0; k < axes_.size(); ++k)
    h = mix64(h ^ static_cast<std::uint64_t>(static_cast<std::uint32_t>(cell[k])));
  return h;
}

std::uint32_t NeighbourGrid::find(const std::int64_t* cell) const {
  const std::size_t D = axes_.size();
  std::uint64_t s = hash(cell) & mask_;
  for (;;) {
    if (head_[s] == kNone) return kNone;
    const std::int32_t* key = &keys_[s * D];
    bool same = true;
    for (std::size_t k = 0; k < D; ++k) same = same && key[k] == cell[k];
    if (same) return static_cast<std::uint32_t>(s);
    s = (s + 1) & mask_;
  }
}

std::uint32_t NeighbourGrid::find_or_add(const std::int64_t* cell) {
  if (const std::uint32_t s = find(cell); s != kNone) return s;
  if (2 * (used_ + 1) > head_.size()) grow();
  const std::size_t D = axes_.size();
  std::uint64_t s = hash(cell) & mask_;
  while (head_[s] != kNone) s = (s + 1) & mask_;
  for (std::size_t k = 0; k < D; ++k) keys_[s * D + k] = static_cast<std::int32_t>(cell[k]);
  ++used_;
  return static_cast<std::uint32_t>(s);  // head still kNone: the caller links a point in
}

void NeighbourGrid::grow() {
  const std::size_t D = axes_.size();
  std::vector<std::int32_t> old_keys = std::move(keys_);
  std::vector<std::uint32_t> old_head = std::move(head_);
  const std::size_t capacity = old_head.size() * 2;
  head_.assign(capacity, kNone);
  keys_.assign(capacity * D, 0);
  mask_ = capacity - 1;
  std::int64_t cell[kMaxDimensions];
  for (std::size_t s = 0; s < old_head.size(); ++s) {
    if (old_head[s] == kNone) continue;
    for (std::size_t k = 0; k < D; ++k) cell[k] = old_keys[s * D + k];
    std::uint64_t t = hash(cell) & mask_;
    while (head_[t] != kNone) t = (t + 1) & mask_;
    for (std::size_t k = 0; k < D; ++k) keys_[t * D + k] = old_keys[s * D + k];
    head_[t] = old_head[s];
  }
}

std::uint32_t NeighbourGrid::insert(const double* point) {
  if (next_.size() >= kNone) throw std::length_error("neighbour grid: too many points");
  std::int64_t cell[kMaxDimensions];
  for (std::size_t k = 0; k < axes_.size(); ++k) cell[k] = coordinate(k, point[k]);
  const std::uint32_t slot = find_or_add(cell);
  const auto index = static_cast<std::uint32_t>(next_.size());
  // Push at the front of the cell's list: a cell's points are visited
  // newest first.
  next_.push_back(head_[slot]);
  head_[slot] = index;
  return index;
}

void NeighbourGrid::clear() {
  head_.assign(kInitialCapacity, kNone);
  keys_.assign(kInitialCapacity * axes_.size(), 0);
  mask_ = kInitialCapacity - 1;
  used_ = 0;
  next_.clear();
}

void NeighbourGrid::reserve(std::size_t points) { next_.reserve(points); }

}  // namespace rli
