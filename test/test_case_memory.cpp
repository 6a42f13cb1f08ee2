#define BOOST_TEST_MODULE case_memory
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <optional>
#include <string>
#include <sstream>
#include <stdexcept>
#include <vector>

// The case memory both memory-based approximators share: the neighbour
// search, the model-free steps of a visit (case addition, refusals) and the
// saved form, checked on their own with a plain Euclidean distance.

#include "agents/case_memory.h"
#include "rlinterface/random.h"

namespace {

double distance2(const double* a, const double* b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1];
  return dx * dx + dy * dy;
}

rli::CaseMemory memory(bool grid, std::size_t max_cases = 1000, std::size_t stride = 1) {
  std::optional<rli::NeighbourGrid> g;
  if (grid) g.emplace(0.3, std::vector<rli::GridAxis>(2));
  return rli::CaseMemory(2, stride, max_cases, std::move(g));
}

// A visit that starts new cases at the value 7.
const std::vector<rli::Neighbour>& visit(rli::CaseMemory& m, const double* z, double radius_k2, double radius_d2,
                                         rli::CaseAddition addition = rli::CaseAddition::before) {
  return m.visit(z, 1.0, 0.0, radius_k2, radius_d2, addition, distance2,
                 [](const std::vector<rli::Neighbour>&, double* v) { v[0] = 7.0; });
}

}  // namespace

BOOST_AUTO_TEST_CASE(grid_and_scan_find_the_same_neighbours_in_index_order) {
  rli::CaseMemory with_grid = memory(true), scan = memory(false);
  rli::Random random(1997, 0);
  for (int i = 0; i < 400; ++i) {
    const double z[2] = {random.uniform(-1.0, 1.0), random.uniform(-1.0, 1.0)};
    const double v = i;
    with_grid.append(z, &v);
    scan.append(z, &v);
  }
  for (int q = 0; q < 50; ++q) {
    const double z[2] = {random.uniform(-1.0, 1.0), random.uniform(-1.0, 1.0)};
    const std::vector<rli::Neighbour> a = with_grid.gather(z, 0.09, distance2);
    const std::vector<rli::Neighbour>& b = scan.gather(z, 0.09, distance2);
    BOOST_REQUIRE_EQUAL(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      BOOST_TEST(a[k].id == b[k].id);
      BOOST_TEST(a[k].d2 == b[k].d2);
      BOOST_TEST(a[k].d2 <= 0.09);
      if (k > 0) BOOST_TEST(a[k - 1].id < a[k].id);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_case_is_added_only_beyond_the_density_threshold) {
  rli::CaseMemory m = memory(true);
  const double origin[2] = {0.0, 0.0}, near[2] = {0.09, 0.0}, far[2] = {0.5, 0.0};
  // Empty memory: the first visit adds a case, counted among its neighbours at distance 0.
  const auto& first = visit(m, origin, 0.04, 0.01);
  BOOST_TEST(m.num_cases() == 1u);
  BOOST_REQUIRE_EQUAL(first.size(), 1u);
  BOOST_TEST(first[0].d2 == 0.0);
  BOOST_TEST(m.values_of(0)[0] == 7.0);
  // Within tau_d (d^2 = 0.0081 <= 0.01): no case, the old one a neighbour.
  const auto& second = visit(m, near, 0.04, 0.01);
  BOOST_TEST(m.num_cases() == 1u);
  BOOST_REQUIRE_EQUAL(second.size(), 1u);
  BOOST_TEST(second[0].d2 == 0.0081, boost::test_tools::tolerance(1e-12));
  // Beyond tau_d and tau_k, with addition after: a case, not a neighbour.
  const auto& third = visit(m, far, 0.04, 0.01, rli::CaseAddition::after);
  BOOST_TEST(m.num_cases() == 2u);
  BOOST_TEST(third.empty());
}

BOOST_AUTO_TEST_CASE(a_full_memory_refuses_and_counts) {
  rli::CaseMemory m = memory(false, 2);
  for (int i = 0; i < 5; ++i) {
    const double z[2] = {static_cast<double>(i), 0.0};
    visit(m, z, 0.04, 0.01);
  }
  BOOST_TEST(m.num_cases() == 2u);
  BOOST_TEST(m.full());
  BOOST_TEST(m.cases_refused() == 3u);
}

BOOST_AUTO_TEST_CASE(saved_cases_reload_bit_for_bit_and_other_shapes_are_refused) {
  rli::CaseMemory m = memory(true, 100, 3);
  rli::Random random(7, 1);
  for (int i = 0; i < 20; ++i) {
    const double z[2] = {random.uniform(-1.0, 1.0), random.uniform(-1.0, 1.0)};
    const double v[3] = {random.uniform(-1.0, 1.0) / 3.0, std::ldexp(1.0, -1070), -0.1};
    m.append(z, v);
  }
  std::stringstream saved;
  m.save(saved, "memory_test", {2, 3});
  rli::CaseMemory back = memory(true, 100, 3);
  back.load(saved, "memory_test", {2, 3}, "test");
  BOOST_TEST(back.num_cases() == m.num_cases());
  BOOST_TEST(back.values() == m.values());
  for (std::size_t i = 0; i < m.num_cases(); ++i) {
    BOOST_TEST(back.position(i)[0] == m.position(i)[0]);
    BOOST_TEST(back.position(i)[1] == m.position(i)[1]);
  }
  const double z[2] = {0.1, 0.2};
  BOOST_TEST(back.gather(z, 0.5, distance2).size() == m.gather(z, 0.5, distance2).size());

  std::stringstream copy;
  m.save(copy, "memory_test", {2, 3});
  rli::CaseMemory other = memory(true, 100, 3);
  BOOST_CHECK_THROW(other.load(copy, "memory_test", {2, 4}, "test"), std::runtime_error);
  std::stringstream small_copy;
  m.save(small_copy, "memory_test", {2, 3});
  rli::CaseMemory small = memory(true, 10, 3);
  BOOST_CHECK_THROW(small.load(small_copy, "memory_test", {2, 3}, "test"), std::runtime_error);
  std::stringstream truncated(copy.str().substr(0, 40));
  BOOST_CHECK_THROW(other.load(truncated, "memory_test", {2, 3}, "test"), std::runtime_error);
}

BOOST_AUTO_TEST_CASE(the_shared_validation_names_the_parameter_and_the_range) {
  try {
    rli::validate_memory_parameters({{"tau_d", 0.1}, {"tau_k", -0.5}}, 10);
    BOOST_ERROR("tau_k = -0.5 was accepted");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(std::string(e.what()) == "tau_k = -0.5 is out of range; accepted: tau_k > 0");
  }
  BOOST_CHECK_THROW(rli::validate_memory_parameters({{"tau_d", NAN}}, 10), std::invalid_argument);
  BOOST_CHECK_THROW(rli::validate_memory_parameters({{"tau_d", 0.1}}, 0), std::invalid_argument);
  BOOST_CHECK_THROW(rli::validate_memory_parameters({{"tau_d", 0.1}}, 11, 10), std::invalid_argument);
  BOOST_CHECK_NO_THROW(rli::validate_memory_parameters({{"tau_d", 0.1}, {"tau_k", 0.2}}, 10, 10));
}
