#pragma once
// The grid of a parameter sweep: axes given as KEY=V1,V2,... and their
// expansion into configurations (one per combination of values) and jobs
// (one per configuration and replication). Everything the sweep runs or
// writes is indexed by these orders, so every process of a distributed run
// expands the same grid to the same indices.

#include <cstddef>
#include <string>
#include <vector>

namespace rli::sweep {

// One swept option and its values, as written on the command line.
struct Axis {
  std::string key;
  std::vector<std::string> values;
};

// Parses "KEY=V1,V2,..." (values separated by ','; when the list holds a
// '|', by '|' instead, so that values holding commas can be swept:
// "skew_exponents=3,2,2|2,2,2"). Throws cli::UsageError naming the argument
// for an empty key, an empty or repeated value.
Axis parse_axis(const std::string& argument);

// Number of configurations of the grid (1 for no axes); throws
// cli::UsageError beyond max_configurations.
inline constexpr std::size_t max_configurations = 1000000;
std::size_t grid_size(const std::vector<Axis>& axes);

// Every combination of values exactly once, as one value index per axis;
// the first axis varies slowest (configuration k is the row-major index).
std::vector<std::vector<std::size_t>> expand_grid(const std::vector<Axis>& axes);

struct Job {
  int configuration = 0;
  int replication = 0;
  friend bool operator==(const Job&, const Job&) = default;
};

// (configuration, replication) for every configuration and replication,
// configuration-major: job j is (j / replications, j % replications).
std::vector<Job> expand_jobs(std::size_t configurations, int replications);

}  // namespace rli::sweep
