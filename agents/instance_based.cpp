#include "agents/instance_based.h"

#include "agents/learned_state.h"
#include "agents/state_action_space.h"
#include "rlinterface/format_number.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rli {

namespace {

constexpr std::size_t kInitialReserve = 4096;  // cases reserved up front
constexpr std::size_t kMaxCasesLimit = 100000000;

[[noreturn]] void bad(const std::string& name, const std::string& value, const std::string& accepted) {
  throw std::invalid_argument(name + " = " + value + " is out of range; accepted: " + accepted);
}

}  // namespace

void InstanceBasedParameters::validate() const {
  if (!(tau_d > 0.0) || !std::isfinite(tau_d)) bad("tau_d", format_number(tau_d), "tau_d > 0");
  if (!(tau_k > 0.0) || !std::isfinite(tau_k)) bad("tau_k", format_number(tau_k), "tau_k > 0");
  if (max_cases < 1 || max_cases > kMaxCasesLimit)
    bad("max_cases", std::to_string(max_cases), "1 to " + std::to_string(kMaxCasesLimit));
}

InstanceBasedParameters InstanceBasedParameters::paper_text() { return text_reading(InstanceBasedParameters{}); }

InstanceBased::InstanceBased(InstanceBasedParameters parameters, const StateActionSpace& space)
    : InstanceBased(std::move(parameters), space.skewed_ranges(), space.state_size(), space.skewed_candidates()) {}

InstanceBased::InstanceBased(InstanceBasedParameters parameters, std::vector<VariableRange> ranges,
                             std::size_t state_size, std::vector<double> candidates)
    : parameters_(parameters), ranges_(std::move(ranges)), state_size_(state_size), dims_(ranges_.size()) {
  parameters_.validate();
  if (state_size_ < 1 || state_size_ >= dims_)
    throw std::invalid_argument("instance-based: the point needs at least one state and one action variable");
  if (dims_ > NeighbourGrid::kMaxDimensions)
    throw std::invalid_argument("instance-based: at most " + std::to_string(NeighbourGrid::kMaxDimensions) +
                                " variables");
  const std::size_t action_size = dims_ - state_size_;
  if (candidates.empty() || candidates.size() % action_size != 0)
    throw std::invalid_argument("instance-based: candidate list has the wrong size");
  num_candidates_ = candidates.size() / action_size;
  candidates_ = candidates;

  space_ = SearchCoordinates(ranges_, dims_, parameters_.scaling, parameters_.wrap_periodic);
  kernel_ = GaussianKernel(parameters_.kernel, parameters_.tau_k);
  radius_k2_ = squared_radius(parameters_.threshold, parameters_.tau_k);
  radius_d2_ = squared_radius(parameters_.threshold, parameters_.tau_d);
  const double radius = std::sqrt(std::max(radius_k2_, radius_d2_));
  // The grid indexes the state variables only: one lookup then serves
  // every candidate action of the one-step search (a grid over the whole
  // point, tried too, was slower: doc/MEMORY_BASED.md).
  if (parameters_.search == NeighbourSearch::grid) grid_.emplace(radius, space_.grid_axes(state_size_));

  // The candidates' action parts in search coordinates.
  z_.assign(dims_, 0.0);
  std::vector<double> point(dims_, 0.0);
  candidate_actions_.resize(candidates.size());
  for (std::size_t c = 0; c < num_candidates_; ++c) {
    std::copy_n(&candidates[c * action_size], action_size, &point[state_size_]);
    space_.map(point.data(), z_.data());
    std::copy_n(&z_[state_size_], action_size, &candidate_actions_[c * action_size]);
  }
  sorted_candidates_ = action_size == 1 && !ranges_[state_size_].periodic &&
                       std::is_sorted(candidate_actions_.begin(), candidate_actions_.end());
  sum_w_.assign(num_candidates_, 0.0);
  sum_wq_.assign(num_candidates_, 0.0);

  const std::size_t reserve = std::min(parameters_.max_cases, kInitialReserve);
  coords_.reserve(reserve * dims_);
  values_.reserve(reserve);
  if (grid_) grid_->reserve(reserve);
  near_.reserve(256);
  weights_.reserve(256);
}

double InstanceBased::state_distance2(const double* c, const double* z) const {
  double d2 = 0.0;
  for (std::size_t k = 0; k < state_size_; ++k) {
    const double d = space_.difference(k, c[k], z[k]);
    d2 += d * d;
  }
  return d2;
}

// The squared Euclidean distance, summed state variables first, then the
// action variables (the one-step search relies on this order).
double InstanceBased::full_distance2(const double* c, const double* z, double state_d2) const {
  double d2 = state_d2;
  for (std::size_t k = state_size_; k < dims_; ++k) {
    const double d = space_.difference(k, c[k], z[k]);
    d2 += d * d;
  }
  return d2;
}

void InstanceBased::gather(const double* z, double radius2, bool state_only) {
  near_.clear();
  for_each_candidate_case(grid_, static_cast<std::uint32_t>(values_.size()), z, [&](std::uint32_t i) {
    const double* c = &coords_[i * dims_];
    const double ds2 = state_distance2(c, z);
    const double d2 = state_only ? ds2 : full_distance2(c, z, ds2);
    if (d2 <= radius2) near_.push_back({i, d2});
  });
  if (grid_) sort_by_index(near_);
}

double InstanceBased::value_at(const double* z) {
  gather(z, radius_k2_, /*state_only=*/false);  // NN_q, eq. 13
  double sum_w = 0.0, sum_wq = 0.0;
  for (const Neighbour& n : near_) {
    const double w = kernel_(n.d2);
    sum_w += w;
    sum_wq += w * values_[n.id];
  }
  return sum_w > 0.0 ? sum_wq / sum_w : 0.0;  // eq. 14; no neighbour: 0
}

double InstanceBased::value(const double* point) {
  space_.map(point, z_.data());
  return value_at(z_.data());
}

void InstanceBased::evaluate_candidates(const double* state, double* q) {
  const std::size_t A = dims_ - state_size_;
  // The cases whose state lies within tau_k of the state, found once, then
  // filtered per candidate action; in index order, as value() sums them.
  std::copy_n(state, state_size_, z_.data());
  for (std::size_t k = state_size_; k < dims_; ++k) z_[k] = ranges_[k].lo;
  space_.map(z_.data(), z_.data());
  gather(z_.data(), radius_k2_, /*state_only=*/true);
  if (sorted_candidates_) {
    // Case by case (in index order, so every candidate's sums are added in
    // the same order as value() adds them), visiting only the candidates
    // whose action is within reach of the case's: |u_c - u_i| <= sqrt(r^2 - d_x^2).
    std::fill(sum_w_.begin(), sum_w_.end(), 0.0);
    std::fill(sum_wq_.begin(), sum_wq_.end(), 0.0);
    const double* cand = candidate_actions_.data();
    const double* cand_end = cand + num_candidates_;
    for (const Neighbour& n : near_) {
      const double* c_point = &coords_[n.id * dims_];
      const double reach = std::sqrt(std::max(0.0, radius_k2_ - n.d2)) * (1.0 + 1e-12) + 1e-300;
      const double u = c_point[state_size_];
      const auto first = static_cast<std::size_t>(std::lower_bound(cand, cand_end, u - reach) - cand);
      const auto last = static_cast<std::size_t>(std::upper_bound(cand, cand_end, u + reach) - cand);
      for (std::size_t c = first; c < last; ++c) {
        z_[state_size_] = cand[c];
        const double d2 = full_distance2(c_point, z_.data(), n.d2);
        if (d2 <= radius_k2_) {  // eq. 13
          const double w = kernel_(d2);
          sum_w_[c] += w;
          sum_wq_[c] += w * values_[n.id];
        }
      }
    }
    for (std::size_t c = 0; c < num_candidates_; ++c) q[c] = sum_w_[c] > 0.0 ? sum_wq_[c] / sum_w_[c] : 0.0;  // eq. 14
    return;
  }
  for (std::size_t c = 0; c < num_candidates_; ++c) {
    std::copy_n(&candidate_actions_[c * A], A, &z_[state_size_]);
    double sum_w = 0.0, sum_wq = 0.0;
    for (const Neighbour& n : near_) {
      const double d2 = full_distance2(&coords_[n.id * dims_], z_.data(), n.d2);
      if (d2 <= radius_k2_) {  // eq. 13
        const double w = kernel_(d2);
        sum_w += w;
        sum_wq += w * values_[n.id];
      }
    }
    q[c] = sum_w > 0.0 ? sum_wq / sum_w : 0.0;  // eq. 14
  }
}

void InstanceBased::evaluate_candidates_naive(const double* state, double* q) {
  const std::size_t A = dims_ - state_size_;
  std::vector<double> point(state, state + state_size_);
  point.resize(dims_);
  for (std::size_t c = 0; c < num_candidates_; ++c) {
    std::copy_n(&candidates_[c * A], A, &point[state_size_]);
    q[c] = value(point.data());
  }
}

std::uint32_t InstanceBased::append(const double* z, double q) {
  const auto id = static_cast<std::uint32_t>(values_.size());
  coords_.insert(coords_.end(), z, z + dims_);
  values_.push_back(q);
  if (grid_) grid_->insert(z);
  traces_.resize(values_.size());
  return id;
}

void InstanceBased::save(std::ostream& out) const {
  out << "instance_based " << values_.size() << ' ' << dims_ << '\n';
  learned_state::write_values(out, coords_);
  learned_state::write_values(out, values_);
}

void InstanceBased::load(std::istream& in) {
  const auto n = learned_state::read_header(in, "instance_based", 2);
  if (n[1] != dims_) throw std::runtime_error("agent file: instance-based cases of another dimension");
  if (n[0] > parameters_.max_cases) throw std::runtime_error("agent file: more cases than max_cases");
  const auto coords = learned_state::read_values(in, n[0] * dims_, "the instance-based cases");
  const auto values = learned_state::read_values(in, n[0], "the instance-based values");
  coords_.clear();
  values_.clear();
  traces_.clear();
  if (grid_) grid_->clear();
  for (std::size_t i = 0; i < n[0]; ++i) append(&coords[i * dims_], values[i]);
}

std::uint32_t InstanceBased::add_case(const double* point, double q) {
  if (memory_full()) throw std::length_error("instance-based: memory is full (max_cases)");
  std::vector<double> z(dims_);
  space_.map(point, z.data());
  return append(z.data(), q);
}

void InstanceBased::neighbours(const double* point, std::vector<std::uint32_t>& out) {
  out.clear();
  space_.map(point, z_.data());
  gather(z_.data(), radius_k2_, /*state_only=*/false);
  for (const Neighbour& n : near_) out.push_back(n.id);
}

void InstanceBased::visit(const double* point, double decay, double cutoff) {
  traces_.decay(decay, cutoff);  // e <- lambda gamma e (eq. 16, "otherwise")
  space_.map(point, z_.data());
  const double* z = z_.data();

  // The cases within max(tau_k, tau_d): enough to decide d_min > tau_d.
  gather(z, std::max(radius_k2_, radius_d2_), /*state_only=*/false);
  double nearest2 = std::numeric_limits<double>::infinity();
  for (const Neighbour& n : near_) nearest2 = std::min(nearest2, n.d2);
  // Keep NN(point) = the cases within tau_k (eq. 13).
  std::size_t kept = 0;
  for (const Neighbour& n : near_)
    if (n.d2 <= radius_k2_) near_[kept++] = n;
  near_.resize(kept);

  // Case addition criterion: d_min > tau_d (section 3.3.3).
  if (nearest2 > radius_d2_) {
    if (memory_full()) {
      ++cases_refused_;
    } else {
      double q0 = 0.0;
      if (parameters_.initial_value == NewCaseValue::estimate) {  // eq. 14 at the new case's position
        double sum_w = 0.0, sum_wq = 0.0;
        for (const Neighbour& n : near_) {
          const double w = kernel_(n.d2);
          sum_w += w;
          sum_wq += w * values_[n.id];
        }
        q0 = sum_w > 0.0 ? sum_wq / sum_w : 0.0;
      }
      const std::uint32_t id = append(z, q0);
      if (parameters_.addition == CaseAddition::before) near_.push_back({id, 0.0});  // the largest index: order kept
    }
  }

  // Replacing traces on NN(point): e_i = K(d_i) / sum_j K(d_j) (eq. 16).
  const std::size_t n = near_.size();
  weights_.resize(n);
  double sum_w = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    weights_[j] = kernel_(near_[j].d2);
    sum_w += weights_[j];
  }
  for (std::size_t j = 0; j < n; ++j) {
    const double e = weights_[j] / sum_w;
    const std::uint32_t i = near_[j].id;
    // A trace below the cut-off is dropped, as decay() does.
    if (e >= cutoff || traces_.get(i) != 0.0) traces_.replace(i, e);
  }
}

}  // namespace rli
