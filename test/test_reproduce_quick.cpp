#define BOOST_TEST_MODULE reproduce_quick
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

BOOST_AUTO_TEST_CASE(quick_run_produces_every_output) {
  const fs::path dir = QUICK_RESULTS;
  fs::remove_all(dir);
  const std::string cmd = std::string(REPRODUCE_BINARY) + " --quick --results " + dir.string() + " > " +
                          (dir.parent_path() / "quick_results.log").string() + " 2>&1";
  BOOST_REQUIRE_EQUAL(std::system(cmd.c_str()), 0);

  std::ifstream in(dir / "summary.json");
  BOOST_REQUIRE(in);
  const auto summary = nlohmann::json::parse(in);  // throws on invalid JSON
  for (const char* key : {"replications", "seed", "wall_seconds", "configurations"})
    BOOST_TEST(summary.contains(key), key);
  const auto& configs = summary["configurations"];
  BOOST_TEST(configs.size() == 13u);  // Tables 6 and 7: LQR + 3 approximators x 2 skewings x 2 problems
  for (const auto& c : configs) {
    for (const char* key : {"id", "environment", "approximator", "skewing", "replications", "trials", "report_trial",
                            "cost", "steps", "first_all_in_bounds_trial", "paper", "wall_seconds"})
      BOOST_TEST(c.contains(key), c.value("id", "?") << " lacks " << key);
    for (const char* key : {"mean", "sd", "se"}) {
      BOOST_TEST(c["cost"].contains(key));
      BOOST_TEST(c["steps"].contains(key));
    }
    BOOST_TEST(fs::file_size(dir / c["trials_csv"].get<std::string>()) > 0u);
  }
  for (const char* f : {"REPORT.md", "fig13_steps_double_integrator.png", "fig13_steps_double_integrator.svg",
                        "fig14_cost_double_integrator.png", "fig14_cost_double_integrator.svg",
                        "fig16_steps_pendulum.png", "fig16_steps_pendulum.svg", "fig17_cost_pendulum.png",
                        "fig17_cost_pendulum.svg"}) {
    BOOST_TEST(fs::exists(dir / f), f);
    if (fs::exists(dir / f)) BOOST_TEST(fs::file_size(dir / f) > 0u, f);
  }
  for (const auto& e : fs::directory_iterator(dir))
    BOOST_TEST(e.path().string().find(".tmp.") == std::string::npos, "leftover " << e.path());
}
