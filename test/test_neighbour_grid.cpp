#define BOOST_TEST_MODULE neighbour_grid
#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

#include "agents/neighbour_grid.h"
#include "rlinterface/random.h"

namespace {

// Minimum-image squared distance over the grid's axes.
double distance2(const double* a, const double* b, const std::vector<rli::GridAxis>& axes) {
  double d2 = 0.0;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    double d = a[k] - b[k];
    if (axes[k].periodic) {
      const double P = axes[k].period;
      if (d > 0.5 * P) d -= P;
      else if (d < -0.5 * P) d += P;
    }
    d2 += d * d;
  }
  return d2;
}

}  // namespace

BOOST_AUTO_TEST_CASE(grid_finds_the_same_neighbours_as_a_brute_force_scan) {
  // Property test over many seeds: random dimension (1-4), radius, periodic
  // axes, clustered points, queries on and between points and exactly at
  // the radius along an axis.
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    BOOST_TEST_CONTEXT("seed " << seed) {
      rli::Random rng(seed, 17);
      const std::size_t D = 1 + rng.below(4);
      const double radius = 0.02 + 0.3 * rng.uniform();
      std::vector<rli::GridAxis> axes(D);
      for (auto& a : axes)
        if (rng.uniform() < 0.3) a = rli::GridAxis{true, -1.0 - rng.uniform(), 0.2 + 3.0 * rng.uniform()};
      rli::NeighbourGrid grid(radius, axes);
      const std::size_t n = 1 + rng.below(1500);
      std::vector<double> points(n * D);
      const double spread = 0.1 + 2.0 * rng.uniform();
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < D; ++k) {
          double x = (rng.uniform() - 0.5) * spread;
          if (i > 0 && rng.uniform() < 0.3) x = points[(i - 1) * D + k] + (rng.uniform() - 0.5) * radius;
          if (axes[k].periodic) {  // the approximators store wrapped coordinates
            x = axes[k].lo + std::fmod(x - axes[k].lo, axes[k].period);
            if (x < axes[k].lo) x += axes[k].period;
          }
          points[i * D + k] = x;
        }
        BOOST_TEST(grid.insert(&points[i * D]) == i);
      }
      BOOST_TEST(grid.size() == n);
      std::vector<double> q(D);
      for (int t = 0; t < 40; ++t) {
        const std::size_t base = rng.below(n);
        for (std::size_t k = 0; k < D; ++k) q[k] = points[base * D + k];
        if (t % 3 == 1) q[rng.below(D)] += radius;  // exactly at the radius (when unwrapped)
        if (t % 3 == 2)
          for (std::size_t k = 0; k < D; ++k) q[k] += (rng.uniform() - 0.5) * 2.0 * radius;
        std::vector<std::uint32_t> expected, found, visited;
        for (std::size_t i = 0; i < n; ++i)
          if (distance2(&points[i * D], q.data(), axes) <= radius * radius) expected.push_back(static_cast<std::uint32_t>(i));
        grid.for_each_candidate(q.data(), [&](std::uint32_t i) {
          visited.push_back(i);
          if (distance2(&points[i * D], q.data(), axes) <= radius * radius) found.push_back(i);
        });
        std::sort(found.begin(), found.end());
        BOOST_TEST_INFO("query " << t);
        BOOST_TEST(found == expected);
        // Each point visited at most once.
        std::sort(visited.begin(), visited.end());
        BOOST_TEST((std::adjacent_find(visited.begin(), visited.end()) == visited.end()));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(periodic_axis_wraps_neighbour_cells) {
  const double pi = 3.14159265358979323846;
  std::vector<rli::GridAxis> axes{rli::GridAxis{true, -pi, 2.0 * pi}, rli::GridAxis{}};
  rli::NeighbourGrid grid(0.05, axes);
  const double a[2] = {pi - 0.01, 0.0};
  grid.insert(a);
  const double q[2] = {-pi + 0.01, 0.0};  // 0.02 away across the wrap
  int hits = 0;
  grid.for_each_candidate(q, [&](std::uint32_t) { ++hits; });
  BOOST_TEST(hits == 1);
  // A query far away along the periodic axis sees nothing.
  const double far[2] = {0.0, 0.0};
  hits = 0;
  grid.for_each_candidate(far, [&](std::uint32_t) { ++hits; });
  BOOST_TEST(hits == 0);
}

BOOST_AUTO_TEST_CASE(non_finite_and_far_queries_are_defined) {
  rli::NeighbourGrid grid(0.1, std::vector<rli::GridAxis>(2));
  const double p[2] = {1e300, -1e300};
  grid.insert(p);
  const double q[2] = {std::nan(""), 0.0};
  int hits = 0;
  grid.for_each_candidate(q, [&](std::uint32_t) { ++hits; });
  BOOST_TEST(hits >= 0);
  grid.clear();
  BOOST_TEST(grid.size() == 0u);
}

BOOST_AUTO_TEST_CASE(bad_grid_parameters_throw) {
  BOOST_CHECK_THROW(rli::NeighbourGrid(0.0, std::vector<rli::GridAxis>(2)), std::invalid_argument);
  BOOST_CHECK_THROW(rli::NeighbourGrid(0.1, std::vector<rli::GridAxis>{}), std::invalid_argument);
  BOOST_CHECK_THROW(rli::NeighbourGrid(0.1, std::vector<rli::GridAxis>(9)), std::invalid_argument);
  BOOST_CHECK_THROW(rli::NeighbourGrid(0.1, std::vector<rli::GridAxis>{rli::GridAxis{true, 0.0, 0.0}}),
                    std::invalid_argument);
}
