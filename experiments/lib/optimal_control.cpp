#include "experiments/lib/optimal_control.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <new>
#include <string>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace rli {
namespace {

constexpr std::uint32_t kTerminal = std::numeric_limits<std::uint32_t>::max();

// One (node, action) transition: its cost and where it lands (kTerminal: it failed).
struct Transition {
  Stencil to;
  double cost = 0.0;
};

// Runs body(begin, end) over [0, n) split into `threads` contiguous blocks.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t, std::size_t)>& body) {
  const auto t = static_cast<std::size_t>(std::clamp(threads, 1, 64));
  if (t == 1 || n < 2 * t) {
    body(0, n);
    return;
  }
  std::vector<std::thread> workers;
  std::vector<std::pair<std::size_t, std::size_t>> inline_blocks;
  for (std::size_t k = 1; k < t; ++k) {
    const std::size_t b = n * k / t, e = n * (k + 1) / t;
    try {
      workers.emplace_back(body, b, e);
    } catch (const std::system_error&) {
      inline_blocks.emplace_back(b, e);  // no thread: run it here
    }
  }
  body(0, n / t);
  for (const auto& [b, e] : inline_blocks) body(b, e);
  for (auto& w : workers) w.join();
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

DpSolution::DpSolution(DpProblem problem, std::vector<std::vector<float>> values, std::vector<double> last)
    : problem_(std::move(problem)), values_(std::move(values)), last_(std::move(last)) {}

double DpSolution::value(int k, const RealVector& x) const {
  if (k <= 0) return 0.0;
  const Stencil s = problem_.grid.stencil(x);
  if (k >= problem_.horizon) return problem_.grid.interpolate(std::span<const double>(last_), s);
  return problem_.grid.interpolate(std::span<const float>(values_[static_cast<std::size_t>(k - 1)]), s);
}

double DpSolution::greedy_action(int k, const RealVector& x) const {
  double best = std::numeric_limits<double>::infinity(), best_u = problem_.actions.front();
  for (const double u : problem_.actions) {
    RealVector next = x;
    bool terminal = false;
    const double cost = problem_.step(next, u, terminal);
    const double q = terminal ? cost : cost + value(k - 1, next);
    if (q < best) {
      best = q;
      best_u = u;
    }
  }
  return best_u;
}

std::size_t DpSolution::bytes() const {
  std::size_t b = last_.size() * sizeof(double);
  for (const auto& v : values_) b += v.size() * sizeof(float);
  return b;
}

DpSolution solve_finite_horizon(const DpProblem& problem, int threads, DpStatistics* statistics) {
  if (problem.actions.empty()) throw std::invalid_argument("dynamic programming: no actions");
  if (problem.horizon < 1) throw std::invalid_argument("dynamic programming: the horizon must be >= 1");
  const StateGrid& grid = problem.grid;
  const std::size_t n = grid.size(), m = problem.actions.size();
  if (static_cast<double>(n) * static_cast<double>(m) > 2147483647.0)
    throw std::invalid_argument("dynamic programming: more than 2^31 transitions (grid nodes x actions)");

  // The transitions do not depend on the time to go: each is simulated once.
  auto start = std::chrono::steady_clock::now();
  std::vector<Transition> table;
  std::vector<std::vector<float>> history;
  try {
    table.resize(n * m);
    history.reserve(static_cast<std::size_t>(problem.horizon - 1));
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("dynamic programming: not enough memory for " + std::to_string(n * m) +
                             " transitions (" + std::to_string(n * m * sizeof(Transition) >> 20) +
                             " MiB); use a smaller grid or fewer actions");
  }
  parallel_for(n, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const RealVector x = grid.node(i);
      for (std::size_t a = 0; a < m; ++a) {
        RealVector next = x;
        bool terminal = false;
        Transition& t = table[i * m + a];
        t.cost = problem.step(next, problem.actions[a], terminal);
        if (terminal) t.to.low = kTerminal;
        else t.to = grid.stencil(next);
      }
    }
  });
  if (statistics != nullptr) {
    statistics->transitions = n * m;
    statistics->table_seconds = seconds_since(start);
  }

  start = std::chrono::steady_clock::now();
  std::vector<double> previous(n, 0.0), current(n, 0.0);  // V_{k-1}, V_k
  for (int k = 1; k <= problem.horizon; ++k) {
    const std::span<const double> v(previous);
    parallel_for(n, threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const Transition* t = &table[i * m];
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t a = 0; a < m; ++a) {
          const double q = t[a].to.low == kTerminal ? t[a].cost : t[a].cost + grid.interpolate(v, t[a].to);
          best = std::min(best, q);
        }
        current[i] = best;
      }
    });
    std::swap(previous, current);
    if (k == problem.horizon) break;
    try {
      history.emplace_back(previous.begin(), previous.end());
    } catch (const std::bad_alloc&) {
      throw std::runtime_error("dynamic programming: not enough memory for the value of " + std::to_string(n) +
                               " nodes at each of " + std::to_string(problem.horizon) +
                               " steps; use a smaller grid or a shorter trial");
    }
  }
  if (statistics != nullptr) statistics->sweep_seconds = seconds_since(start);
  return DpSolution(problem, std::move(history), std::move(previous));
}

}  // namespace rli
