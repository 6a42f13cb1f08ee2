#define BOOST_TEST_MODULE cmac
#include <boost/test/unit_test.hpp>
#include <cstdint>
#include <vector>

#include "agents/active_traces.h"
#include "agents/cmac.h"
#include "rlinterface/random.h"

namespace tt = boost::test_tools;

namespace {
std::vector<rli::VariableRange> unit_ranges(std::size_t n) {
  std::vector<rli::VariableRange> r;
  for (std::size_t i = 0; i < n; ++i) {
    std::string name = std::to_string(i);
    name.insert(name.begin(), 'x');
    r.push_back({name, 0.0, 1.0, false});
  }
  return r;
}
}  // namespace

BOOST_AUTO_TEST_CASE(paper_layout_is_table_1) {
  // 12:p,v,a;12:p,v;6:p;6:v with 12 intervals each, and its generalisation.
  const auto g = rli::CmacParameters::paper_layout(/*state_size=*/2, /*action_size=*/1);
  BOOST_TEST_REQUIRE(g.size() == 4u);
  BOOST_TEST(g[0].tilings == 12);
  BOOST_TEST(g[0].variables == (std::vector<std::size_t>{0, 1, 2}), tt::per_element());
  BOOST_TEST(g[1].tilings == 12);
  BOOST_TEST(g[1].variables == (std::vector<std::size_t>{0, 1}), tt::per_element());
  BOOST_TEST(g[2].tilings == 6);
  BOOST_TEST(g[2].variables == (std::vector<std::size_t>{0}), tt::per_element());
  BOOST_TEST(g[3].variables == (std::vector<std::size_t>{1}), tt::per_element());
  for (const auto& group : g) BOOST_TEST(group.intervals == std::vector<int>(group.variables.size(), 12), tt::per_element());
  const auto g4 = rli::CmacParameters::paper_layout(4, 1, 6);
  BOOST_TEST(g4.size() == 6u);
  BOOST_TEST(g4[0].variables.size() == 5u);
  BOOST_TEST(g4[5].intervals[0] == 6);
  BOOST_CHECK_THROW(rli::CmacParameters::paper_layout(2, 1, 0), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(tile_indices_by_hand) {
  // Two tilings over (x0, u) with 2 intervals each on [0, 1]: 3 x 3 tiles
  // per tiling; tiling k is displaced by k/2 of a tile (offset 0 and 0.5).
  rli::CmacParameters p;
  p.groups = {{2, {0, 1}, {2, 2}}};
  rli::Cmac cmac(p, unit_ranges(2), 1, {0.1, 0.9});
  BOOST_TEST(cmac.num_weights() == 18u);
  std::uint32_t tiles[2];
  const double point[2] = {0.3, 0.8};
  cmac.active_tiles(point, tiles);
  // Tiling 0: x0 -> floor(0.6) = 0, u -> floor(1.6) = 1: index 0 + 1*3 = 3.
  BOOST_TEST(tiles[0] == 3u);
  // Tiling 1 (base 9): x0 -> floor(0.6 + 0.5) = 1, u -> floor(1.6 + 0.5) = 2: 9 + 1 + 2*3 = 16.
  BOOST_TEST(tiles[1] == 16u);
  cmac.weights()[3] = 1.5;
  cmac.weights()[16] = -0.25;
  BOOST_TEST(cmac.value(point) == 1.25);  // eq. 10
  // Values beyond the range fall in the edge tiles.
  const double outside[2] = {-3.0, 7.0};
  cmac.active_tiles(outside, tiles);
  BOOST_TEST(tiles[0] == 0u + 2u * 3u);
}

BOOST_AUTO_TEST_CASE(periodic_variables_wrap_when_asked) {
  rli::CmacParameters p;
  p.groups = {{1, {0, 1}, {4, 2}}};
  p.wrap_periodic = true;
  auto ranges = unit_ranges(2);
  ranges[0].periodic = true;
  rli::Cmac cmac(p, ranges, 1, {0.5});
  BOOST_TEST(cmac.num_weights() == 4u * 3u);  // 4 tiles around the circle
  std::uint32_t a, b;
  const double p1[2] = {0.999, 0.5}, p2[2] = {-0.001, 0.5};
  cmac.active_tiles(p1, &a);
  cmac.active_tiles(p2, &b);
  BOOST_TEST(a == b);
}

BOOST_AUTO_TEST_CASE(fast_one_step_search_equals_per_action_evaluation_bit_for_bit) {
  for (const bool hashed : {false, true}) {
    rli::CmacParameters p;
    p.groups = rli::CmacParameters::paper_layout(2, 1, 12);  // 12:a,b,u;12:a,b;6:a;6:b
    p.memory_size = hashed ? 4099 : 0;
    p.offsets = hashed ? rli::TileOffsets::asymmetric : rli::TileOffsets::uniform;
    std::vector<double> candidates;
    for (int i = 0; i < 25; ++i) candidates.push_back(-0.96 + 0.08 * i);
    auto ranges = unit_ranges(3);
    for (auto& r : ranges) r.lo = -1.0;
    rli::Cmac cmac(p, ranges, 2, candidates);
    rli::Random random(7);
    for (auto& w : cmac.weights()) w = random.uniform(-1.0, 1.0);
    double fast[25], naive[25];
    for (int trial = 0; trial < 200; ++trial) {
      const double state[2] = {random.uniform(-1.2, 1.2), random.uniform(-1.2, 1.2)};
      cmac.evaluate_candidates(state, fast);
      cmac.evaluate_candidates_naive(state, naive);
      for (int c = 0; c < 25; ++c) BOOST_TEST(fast[c] == naive[c]);  // exact equality
    }
  }
}

BOOST_AUTO_TEST_CASE(the_fused_update_and_decay_equal_the_two_passes_bit_for_bit) {
  // ActiveTraces::add_to_and_decay against add_to then decay: the same
  // weights and the same traces (some decay below the cut-off and go).
  rli::Random random(11);
  rli::ActiveTraces two, fused;
  two.resize(200);
  fused.resize(200);
  for (std::uint32_t f = 0; f < 200; f += 3) {
    const double e = random.uniform() < 0.3 ? 1.5e-3 * random.uniform() : random.uniform();
    two.replace(f, e);
    fused.replace(f, e);
  }
  std::vector<double> w_two(200), w_fused;
  for (double& w : w_two) w = random.uniform(-1.0, 1.0);
  w_fused = w_two;
  const double step = 0.37, factor = 0.495, cutoff = 1e-3;
  for (int round = 0; round < 6; ++round) {
    two.add_to(w_two, step);
    two.decay(factor, cutoff);
    fused.add_to_and_decay(w_fused, step, factor, cutoff);
    BOOST_TEST(w_fused == w_two, tt::per_element());  // exact equality
    BOOST_TEST(fused.size() == two.size());
    for (std::uint32_t f = 0; f < 200; ++f) BOOST_TEST(fused.get(f) == two.get(f));
  }
  BOOST_TEST(two.size() < 67u);  // the cut-off removed some
}

BOOST_AUTO_TEST_CASE(replacing_traces_and_the_update) {
  rli::CmacParameters p;
  p.groups = {{2, {0, 1}, {2, 2}}};
  rli::Cmac cmac(p, unit_ranges(2), 1, {0.1, 0.9});
  const double point[2] = {0.3, 0.8};
  cmac.visit(point, 0.5, 1e-3);
  cmac.visit(point, 0.5, 1e-3);  // replacing: stays 1/|F|, does not accumulate
  BOOST_TEST(cmac.traces().size() == 2u);
  BOOST_TEST(cmac.traces().get(3) == 0.5);
  BOOST_TEST(cmac.traces().get(16) == 0.5);
  cmac.update(0.2);  // w += 0.2 * e (eq. 11)
  BOOST_TEST(cmac.weights()[3] == 0.1);
  BOOST_TEST(cmac.value(point) == 0.2);
  const double other[2] = {0.9, 0.1};
  cmac.visit(other, 0.5, 1e-3);  // old traces decay to 0.25
  BOOST_TEST(cmac.traces().get(3) == 0.25);
  BOOST_TEST(cmac.traces().size() == 4u);
  for (int i = 0; i < 10; ++i) cmac.visit(other, 0.5, 1e-3);
  BOOST_TEST(cmac.traces().get(3) == 0.0);  // cut off below 1e-3
  BOOST_TEST(cmac.traces().size() == 2u);
  cmac.begin_trial();
  BOOST_TEST(cmac.traces().size() == 0u);
}

BOOST_AUTO_TEST_CASE(bad_layouts_are_rejected) {
  rli::CmacParameters p;
  p.groups = {{2, {0, 5}, {2, 2}}};
  BOOST_CHECK_THROW(rli::Cmac(p, unit_ranges(2), 1, {0.5}), std::invalid_argument);
  p.groups = {{1, {0, 1}, {100000, 100000}}};
  BOOST_CHECK_THROW(rli::Cmac(p, unit_ranges(2), 1, {0.5}), std::invalid_argument);  // too many tiles
  p.memory_size = 1024;  // ... unless hashed
  BOOST_CHECK_NO_THROW(rli::Cmac(p, unit_ranges(2), 1, {0.5}));
}
