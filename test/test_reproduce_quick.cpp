#define BOOST_TEST_MODULE reproduce_quick
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

// The data rows of a trials.csv (its "#" lines record the options, which
// differ between reproduce and a main only by the main's own file options).
std::vector<std::string> rows(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') out.push_back(line);
  return out;
}

}  // namespace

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
  // Tables 6 and 7: LQR + 3 approximators x 2 skewings x 2 problems, and the two optima.
  BOOST_TEST(configs.size() == 15u);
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

  // The values: each cell of the quick run equals the same configuration run
  // alone by its own main, trial for trial, and its summary agrees with them.
  for (const auto& [main, id] : {std::pair{PENDULUM_CASE_BASED_BINARY, "pendulum/case_based/nonuniform"},
                                 {DOUBLE_INTEGRATOR_CMAC_BINARY, "double_integrator/cmac/uniform"}}) {
    std::string skewing = id;
    skewing = skewing.substr(skewing.rfind('/') + 1);
    const fs::path alone = dir.parent_path() / "quick_alone";
    fs::remove_all(alone);
    const std::string run = std::string(main) + " --replications 2 --trials 10 --report_trial 10 --skewing " +
                            skewing + " -o " + alone.string() + " > " + (alone.string() + ".log") + " 2>&1";
    BOOST_REQUIRE_EQUAL(std::system(run.c_str()), 0);
    const nlohmann::json* cell = nullptr;
    for (const auto& c : configs)
      if (c["id"] == id) cell = &c;
    BOOST_REQUIRE(cell != nullptr);
    BOOST_TEST(rows(dir / (*cell)["trials_csv"].get<std::string>()) == rows(alone / "trials.csv"), id);
    BOOST_TEST(rows(alone / "trials.csv").size() == 2u * 10u + 1u);  // the column names and 2 x 10 trials
    std::ifstream s(alone / "summary.json");
    const auto own = nlohmann::json::parse(s)["configurations"][0];
    BOOST_TEST(own["cost"]["mean"].get<double>() == (*cell)["cost"]["mean"].get<double>(), id);
    BOOST_TEST(own["steps"]["mean"].get<double>() == (*cell)["steps"]["mean"].get<double>(), id);
  }
}
