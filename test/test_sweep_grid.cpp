// The sweep's job expansion covers the grid exactly once, in the documented
// order; its journal records round-trip exactly and a damaged line is
// refused; the scheduler runs every job once on threads.
#define BOOST_TEST_MODULE sweep_grid
#include <boost/test/unit_test.hpp>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <unistd.h>

#include "experiments/lib/cli.h"
#include "experiments/lib/sweep_grid.h"
#include "experiments/lib/sweep_journal.h"
#include "experiments/lib/sweep_scheduler.h"

using namespace rli::sweep;

BOOST_AUTO_TEST_CASE(an_axis_is_parsed_as_written) {
  const Axis a = parse_axis("sarsa.alpha=0.05, 0.1,0.2");
  BOOST_TEST(a.key == "sarsa.alpha");
  BOOST_TEST((a.values == std::vector<std::string>{"0.05", "0.1", "0.2"}));
  const Axis k = parse_axis("skew_exponents=3,2,2|2,2,2");  // values holding commas
  BOOST_TEST((k.values == std::vector<std::string>{"3,2,2", "2,2,2"}));
  BOOST_TEST(parse_axis("--sarsa.lambda=0.5").key == "sarsa.lambda");
  for (const char* bad : {"sarsa.alpha", "=1,2", "sarsa.alpha=", "sarsa.alpha=1,,2", "sarsa.alpha=1,2,1"})
    BOOST_CHECK_THROW(parse_axis(bad), rli::cli::UsageError);
}

BOOST_AUTO_TEST_CASE(the_expansion_covers_the_grid_exactly_once) {
  const std::vector<Axis> axes{{"a", {"1", "2", "3"}}, {"b", {"x", "y"}}, {"c", {"p", "q", "r", "s"}}};
  const auto points = expand_grid(axes);
  BOOST_TEST(points.size() == 24u);
  BOOST_TEST(grid_size(axes) == 24u);
  std::set<std::vector<std::size_t>> seen(points.begin(), points.end());
  BOOST_TEST(seen.size() == points.size());  // no combination twice
  for (std::size_t i = 0; i < 3; ++i)        // every combination once
    for (std::size_t j = 0; j < 2; ++j)
      for (std::size_t k = 0; k < 4; ++k) BOOST_TEST(seen.count({i, j, k}) == 1u);
  // Row-major: configuration k is ((i * 2) + j) * 4 + k, the first axis slowest.
  for (std::size_t n = 0; n < points.size(); ++n) BOOST_TEST((points[n][0] * 2 + points[n][1]) * 4 + points[n][2] == n);
  BOOST_TEST(expand_grid({}).size() == 1u);  // no axis: the base configuration alone

  const auto jobs = expand_jobs(points.size(), 5);
  BOOST_TEST(jobs.size() == 120u);
  std::set<std::pair<int, int>> job_set;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    BOOST_TEST(jobs[j].configuration == static_cast<int>(j / 5));
    BOOST_TEST(jobs[j].replication == static_cast<int>(j % 5));
    job_set.insert({jobs[j].configuration, jobs[j].replication});
  }
  BOOST_TEST(job_set.size() == jobs.size());
}

BOOST_AUTO_TEST_CASE(a_grid_too_large_is_refused) {
  std::vector<Axis> axes;
  for (char i = 0; i < 7; ++i) axes.push_back({std::string(1, static_cast<char>('a' + i)), {"1", "2", "3", "4", "5", "6", "7", "8"}});
  BOOST_CHECK_THROW(grid_size(axes), rli::cli::UsageError);  // 8^7 > max_configurations
}

namespace {
JobRecord sample(int k, int r) {
  JobRecord rec;
  rec.job = {k, r};
  rec.hash = "0123456789abcdef";
  rec.seconds = 0.25;
  rec.result.finished = true;
  rec.result.diverged = r % 2 == 1;
  rec.result.message = r % 2 == 1 ? "pendulum/cmac/uniform, replication 1: diverged, at trial 3" : "";
  rec.result.cases_refused = 7;
  for (int t = 0; t < 5; ++t) rec.result.trials.push_back({200 - t, 1.0 / (t + 3) + 1e-17 * t, 10u * t, t != 2});
  return rec;
}
}  // namespace

BOOST_AUTO_TEST_CASE(journal_records_round_trip_exactly) {
  for (int r = 0; r < 2; ++r) {
    const JobRecord rec = sample(3, r);
    const std::string line = encode(rec);
    BOOST_TEST(line.find('\n') == std::string::npos);
    const auto back = decode(line);
    BOOST_REQUIRE(back.has_value());
    BOOST_TEST((back->job == rec.job));
    BOOST_TEST(back->hash == rec.hash);
    BOOST_TEST(back->result.diverged == rec.result.diverged);
    BOOST_TEST(back->result.message == rec.result.message);
    BOOST_TEST(back->result.cases_refused == rec.result.cases_refused);
    BOOST_REQUIRE(back->result.trials.size() == rec.result.trials.size());
    for (std::size_t t = 0; t < rec.result.trials.size(); ++t) {
      BOOST_TEST(back->result.trials[t].cost == rec.result.trials[t].cost);  // bit for bit
      BOOST_TEST(back->result.trials[t].steps == rec.result.trials[t].steps);
      BOOST_TEST(back->result.trials[t].cases == rec.result.trials[t].cases);
      BOOST_TEST(back->result.trials[t].in_bounds == rec.result.trials[t].in_bounds);
    }
    std::string torn = line.substr(0, line.size() / 2);
    BOOST_TEST(!decode(torn).has_value());
    std::string flipped = line;
    flipped[10] = flipped[10] == '1' ? '2' : '1';
    BOOST_TEST(!decode(flipped).has_value());
  }
}

BOOST_AUTO_TEST_CASE(a_torn_journal_line_is_ignored_and_does_not_swallow_the_next) {
  const auto dir = std::filesystem::temp_directory_path() / ("rli_test_sweep_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = journal_path(dir);
  {
    Journal j(path);
    j.append(encode(sample(0, 0)));
  }
  {
    std::ofstream out(path, std::ios::app);
    out << encode(sample(0, 1)).substr(0, 20);  // a kill in the middle of a line
  }
  {
    Journal j(path);
    j.append(encode(sample(1, 0)));
  }
  const auto contents = read_journal(path);
  BOOST_TEST(contents.records.size() == 2u);
  BOOST_TEST(contents.damaged == 1);
  BOOST_TEST(contents.records[1].job.configuration == 1);
  std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(the_scheduler_runs_every_job_once_on_threads) {
  const auto jobs = expand_jobs(7, 3);
  std::mutex m;
  std::multiset<std::pair<int, int>> ran;
  JobRunner run = [&](const Job& job, const std::atomic<bool>&) -> std::optional<JobRecord> {
    JobRecord rec = sample(job.configuration, job.replication);
    return rec;
  };
  CoordinatorOptions options;
  options.threads = 3;
  options.on_record = [&](const JobRecord& rec) {
    std::lock_guard<std::mutex> lock(m);
    ran.insert({rec.job.configuration, rec.job.replication});
  };
  const auto result = coordinate(jobs, run, nullptr, options);
  BOOST_TEST(result.error.empty());
  BOOST_TEST(result.finished == 21);
  BOOST_TEST(ran.size() == 21u);
  for (const Job& j : jobs) BOOST_TEST(ran.count({j.configuration, j.replication}) == 1u);
}
