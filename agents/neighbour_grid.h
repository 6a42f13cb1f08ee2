#pragma once
/// \file
/// A uniform grid hash for fixed-radius neighbour search in a few dimensions
/// (the memory-based approximators of section 3.3.3 look up the cases within
/// tau_k of a query, eqs.\ 13 and 17, and the nearest case to compare with
/// tau_d). Space is cut into cells at least as wide as the search radius R,
/// so every point within Euclidean distance R of a query lies in the query's
/// cell or in one of its 3^D neighbours; only those cells are visited. The
/// grid returns candidates, not neighbours: the caller computes its own
/// distance (wrapped differences, a metric matrix, ...) and filters.
///
/// Cells are kept in an open-addressing hash table keyed by their integer
/// coordinates; the points of a cell form an intrusive singly-linked list
/// (head per cell, `next` per point), so inserting is O(1) amortised and a
/// query allocates nothing. Points are identified by their insertion index.
///
/// A periodic axis (the pendulum's angle when distances wrap) is cut into a
/// whole number of cells n >= 1, each at least R wide, and its cell index is
/// taken modulo n, so the neighbour cells wrap too (each cell is still
/// visited once). The caller measures periodic differences by the minimum
/// image, as the approximators do.
///
/// Measured against a brute-force scan in doc/MEMORY_BASED.md.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace rli {

/// How the grid treats one dimension: unbounded, or periodic with a given start and period.
struct GridAxis {
  /// The axis wraps around (the cell index is taken modulo the cells per period).
  bool periodic = false;
  double lo = 0.0;      ///< periodic axes: the period starts here
  double period = 0.0;  ///< periodic axes: > 0
};

/// Uniform grid hash for fixed-radius neighbour search over a few dimensions
/// (see neighbour_grid.h): it yields candidate points, the caller filters them
/// by its own distance.
class NeighbourGrid {
 public:
  /// The most dimensions a grid indexes.
  static constexpr std::size_t kMaxDimensions = 8;
  /// End-of-list and empty-slot mark.
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

  /// One GridAxis per indexed dimension (the first axes.size() coordinates
  /// of every point given); `radius` > 0 is the largest search radius.
  NeighbourGrid(double radius, std::vector<GridAxis> axes);

  /// Number of indexed dimensions.
  std::size_t dimensions() const { return axes_.size(); }
  /// Number of points inserted.
  std::size_t size() const { return next_.size(); }
  /// Number of non-empty cells.
  std::size_t num_cells() const { return used_; }
  /// The search radius the cells are sized for.
  double radius() const { return radius_; }

  /// Adds a point (its first dimensions() coordinates are read); returns its
  /// index, which is the number of points inserted before it.
  std::uint32_t insert(const double* point);
  /// Removes every point; the next one inserted gets index 0.
  void clear();
  /// Reserves room for `points` points.
  void reserve(std::size_t points);

  /// Calls f(index) for every point in the 3^D cells around q: a superset of
  /// the points within `radius` of q, each visited once, in a fixed order.
  template <class F>
  void for_each_candidate(const double* q, F&& f) const {
    const std::size_t D = axes_.size();
    std::int64_t base[kMaxDimensions];
    std::int64_t lo[kMaxDimensions], count[kMaxDimensions], off[kMaxDimensions];
    std::int64_t cell[kMaxDimensions];
    for (std::size_t k = 0; k < D; ++k) {
      base[k] = coordinate(k, q[k]);
      const Axis& a = axes_[k];
      if (a.periodic && a.cells < 3) {
        lo[k] = -base[k];  // all cells 0..cells-1
        count[k] = a.cells;
      } else {
        lo[k] = -1;
        count[k] = 3;
      }
      off[k] = 0;
    }
    for (;;) {
      for (std::size_t k = 0; k < D; ++k) {
        std::int64_t c = base[k] + lo[k] + off[k];
        const Axis& a = axes_[k];
        if (a.periodic) c = c < 0 ? c + a.cells : (c >= a.cells ? c - a.cells : c);
        cell[k] = c;
      }
      const std::uint32_t slot = find(cell);
      if (slot != kNone)
        for (std::uint32_t i = head_[slot]; i != kNone; i = next_[i]) f(i);
      std::size_t k = 0;
      while (k < D && ++off[k] == count[k]) off[k++] = 0;
      if (k == D) break;
    }
  }

 private:
  struct Axis {
    bool periodic;
    double lo;
    double inverse_width;  ///< 1 / cell width
    std::int64_t cells;    ///< periodic axes: cells per period
  };

  std::int64_t coordinate(std::size_t k, double x) const;
  std::uint64_t hash(const std::int64_t* cell) const;
  std::uint32_t find(const std::int64_t* cell) const;  ///< slot or kNone
  std::uint32_t find_or_add(const std::int64_t* cell);
  void grow();

  double radius_;
  std::vector<Axis> axes_;
  /// Hash table: per slot the cell's coordinates and the head of its list.
  std::vector<std::int32_t> keys_;  ///< capacity * D
  std::vector<std::uint32_t> head_; ///< capacity; kNone marks an empty slot
  std::size_t used_ = 0;
  std::uint64_t mask_ = 0;
  std::vector<std::uint32_t> next_;  ///< per point: the next point of its cell
};

/// Calls f(i) for every case that may lie within the grid's radius of q, or,
/// without a grid (the brute-force search), for every one of the `count` cases.
template <class F>
void for_each_candidate_case(const std::optional<NeighbourGrid>& grid, std::uint32_t count, const double* q, F&& f) {
  if (grid) {
    grid->for_each_candidate(q, f);
  } else {
    for (std::uint32_t i = 0; i < count; ++i) f(i);
  }
}

}  // namespace rli
