#include "agents/instance_based.h"

#include "agents/state_action_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rli {

void InstanceBasedParameters::validate() const {
  validate_memory_parameters({{"tau_d", tau_d}, {"tau_k", tau_k}}, max_cases);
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
  std::optional<NeighbourGrid> grid;
  if (parameters_.search == NeighbourSearch::grid) grid.emplace(radius, space_.grid_axes(state_size_));
  memory_ = CaseMemory(dims_, 1, parameters_.max_cases, std::move(grid));

  // The candidates' action parts in search coordinates.
  z_.assign(dims_, 0.0);
  search_z_.assign(dims_, 0.0);
  searched_.reserve(256);
  reuse_search_ = radius_d2_ <= radius_k2_;
  std::vector<double> point(dims_, 0.0);
  candidate_actions_.resize(candidates.size());
  for (std::size_t c = 0; c < num_candidates_; ++c) {
    std::copy_n(&candidates[c * action_size], action_size, &point[state_size_]);
    space_.map(point.data(), z_.data());
    std::copy_n(&z_[state_size_], action_size, &candidate_actions_[c * action_size]);
  }
  sorted_candidates_ = action_size == 1 && !ranges_[state_size_].periodic &&
                       std::is_sorted(candidate_actions_.begin(), candidate_actions_.end());
  if (sorted_candidates_) {
    // (u_i - u_c)^2 for every pair of candidates, computed as
    // full_distance2() computes the action term, so that a case sitting at
    // a candidate's action finds the same squared distances, bit for bit.
    action_d2_.resize(num_candidates_ * num_candidates_);
    for (std::size_t i = 0; i < num_candidates_; ++i)
      for (std::size_t c = 0; c < num_candidates_; ++c) {
        const double d = space_.difference(state_size_, candidate_actions_[i], candidate_actions_[c]);
        action_d2_[i * num_candidates_ + c] = d * d;
      }
  }
  sum_w_.assign(num_candidates_, 0.0);
  sum_wq_.assign(num_candidates_, 0.0);
  weights_.reserve(256);
}

// Search coordinates -> the approximator's, f, and back, for the state part
// only: the action coordinates are left as they are, bit for bit.
void InstanceBased::remap_states(const std::function<void(double*)>& f) {
  std::vector<double> point(dims_), z(dims_);
  memory_.move_positions([&](double* position) {
    for (std::size_t k = 0; k < dims_; ++k) point[k] = space_.unmap(k, position[k]);
    f(point.data());
    space_.map(point.data(), z.data());
    std::copy_n(z.data(), state_size_, position);
  });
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

const std::vector<Neighbour>& InstanceBased::gather(const double* z, double radius2, bool state_only) {
  if (state_only) return memory_.gather(z, radius2, [&](const double* c, const double* q) { return state_distance2(c, q); });
  return memory_.gather(z, radius2, [&](const double* c, const double* q) {
    return full_distance2(c, q, state_distance2(c, q));
  });
}

double InstanceBased::weighted_mean(const std::vector<Neighbour>& near) const {
  const std::vector<double>& values = memory_.values();
  double sum_w = 0.0, sum_wq = 0.0;
  for (const Neighbour& n : near) {
    const double w = kernel_(n.d2);
    sum_w += w;
    sum_wq += w * values[n.id];
  }
  return sum_w > 0.0 ? sum_wq / sum_w : 0.0;  // eq. 14; no neighbour: 0
}

double InstanceBased::value(const double* point) {
  space_.map(point, z_.data());
  return weighted_mean(gather(z_.data(), radius_k2_, /*state_only=*/false));  // NN_q, eq. 13
}

void InstanceBased::evaluate_candidates(const double* state, double* q) {
  const std::size_t A = dims_ - state_size_;
  // The cases whose state lies within tau_k of the state, found once, then
  // filtered per candidate action; in index order, as value() sums them.
  double* z = search_z_.data();
  std::copy_n(state, state_size_, z);
  for (std::size_t k = state_size_; k < dims_; ++k) z[k] = ranges_[k].lo;
  space_.map(z, z);
  memory_.gather(z, radius_k2_, [&](const double* c, const double* q) { return state_distance2(c, q); }, searched_);
  const std::vector<Neighbour>& near = searched_;
  const std::vector<double>& values = memory_.values();
  if (sorted_candidates_) {
    // Case by case (in index order, so every candidate's sums are added in
    // the same order as value() adds them), visiting only the candidates
    // whose action is within reach of the case's.
    std::fill(sum_w_.begin(), sum_w_.end(), 0.0);
    std::fill(sum_wq_.begin(), sum_wq_.end(), 0.0);
    index_case_actions();
    const double* cand = candidate_actions_.data();
    const double* cand_end = cand + num_candidates_;
    const std::size_t N = num_candidates_;
    auto add = [&](std::size_t c, double d2, double v) {
      const double w = kernel_(d2);
      sum_w_[c] += w;
      sum_wq_[c] += w * v;
    };
    for (const Neighbour& n : near) {
      const double v = values[n.id];
      const std::int32_t at = case_candidate_[n.id];
      if (at >= 0) {
        // The case sits at candidate `at`: the squared distances come from
        // the table and grow away from `at` (the candidates are sorted), so
        // the candidates within tau_k (eq. 13) are the run around it.
        const auto i = static_cast<std::size_t>(at);
        const double* row = &action_d2_[i * N];
        for (std::size_t c = i; c < N; ++c) {
          const double d2 = n.d2 + row[c];
          if (d2 > radius_k2_) break;
          add(c, d2, v);
        }
        for (std::size_t c = i; c-- > 0;) {
          const double d2 = n.d2 + row[c];
          if (d2 > radius_k2_) break;
          add(c, d2, v);
        }
        continue;
      }
      // Elsewhere (a case added or loaded off the candidates): the
      // candidates with |u_c - u_i| <= sqrt(r^2 - d_x^2), found by bisection.
      const double* c_point = memory_.position(n.id);
      const double reach = std::sqrt(std::max(0.0, radius_k2_ - n.d2)) * (1.0 + 1e-12) + 1e-300;
      const double u = c_point[state_size_];
      const auto first = static_cast<std::size_t>(std::lower_bound(cand, cand_end, u - reach) - cand);
      const auto last = static_cast<std::size_t>(std::upper_bound(cand, cand_end, u + reach) - cand);
      for (std::size_t c = first; c < last; ++c) {
        z[state_size_] = cand[c];
        const double d2 = full_distance2(c_point, z, n.d2);
        if (d2 <= radius_k2_) add(c, d2, v);  // eq. 13
      }
    }
    for (std::size_t c = 0; c < num_candidates_; ++c) q[c] = sum_w_[c] > 0.0 ? sum_wq_[c] / sum_w_[c] : 0.0;  // eq. 14
    return;
  }
  for (std::size_t c = 0; c < num_candidates_; ++c) {
    std::copy_n(&candidate_actions_[c * A], A, &z[state_size_]);
    double sum_w = 0.0, sum_wq = 0.0;
    for (const Neighbour& n : near) {
      const double d2 = full_distance2(memory_.position(n.id), z, n.d2);
      if (d2 <= radius_k2_) {  // eq. 13
        const double w = kernel_(d2);
        sum_w += w;
        sum_wq += w * values[n.id];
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

void InstanceBased::save(std::ostream& out) const { memory_.save(out, "instance_based", {dims_}); }

void InstanceBased::load(std::istream& in) {
  memory_.load(in, "instance_based", {dims_}, "instance-based");
  case_candidate_.clear();
}

void InstanceBased::index_case_actions() {
  const double* cand = candidate_actions_.data();
  const double* cand_end = cand + num_candidates_;
  for (std::size_t i = case_candidate_.size(); i < memory_.num_cases(); ++i) {
    const double u = memory_.position(i)[state_size_];
    const double* at = std::lower_bound(cand, cand_end, u);
    case_candidate_.push_back(at != cand_end && *at == u ? static_cast<std::int32_t>(at - cand) : -1);
  }
}

std::uint32_t InstanceBased::add_case(const double* point, double q) {
  if (memory_full()) throw std::length_error("instance-based: memory is full (max_cases)");
  std::vector<double> z(dims_);
  space_.map(point, z.data());
  return memory_.append(z.data(), &q);
}

void InstanceBased::neighbours(const double* point, std::vector<std::uint32_t>& out) {
  out.clear();
  space_.map(point, z_.data());
  for (const Neighbour& n : gather(z_.data(), radius_k2_, /*state_only=*/false)) out.push_back(n.id);
}

void InstanceBased::initial_value(const std::vector<Neighbour>& near, double* q0) const {
  if (parameters_.initial_value == NewCaseValue::estimate) q0[0] = weighted_mean(near);  // eq. 14 there
}

void InstanceBased::set_traces(const std::vector<Neighbour>& near, double cutoff) {
  // Replacing traces on NN(point): e_i = K(d_i) / sum_j K(d_j) (eq. 16).
  const std::size_t n = near.size();
  weights_.resize(n);
  double sum_w = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    weights_[j] = kernel_(near[j].d2);
    sum_w += weights_[j];
  }
  for (std::size_t j = 0; j < n; ++j) memory_.replace_trace(near[j].id, weights_[j] / sum_w, cutoff);
}

void InstanceBased::visit(const double* point, double decay, double cutoff) {
  space_.map(point, z_.data());
  // Decay, NN(point) within tau_k (eq. 13), and a new case when d_min > tau_d.
  const std::vector<Neighbour>& near = memory_.visit(
      z_.data(), decay, cutoff, radius_k2_, radius_d2_, parameters_.addition,
      [&](const double* c, const double* q) { return full_distance2(c, q, state_distance2(c, q)); },
      [&](const std::vector<Neighbour>& nn, double* q0) { initial_value(nn, q0); });
  set_traces(near, cutoff);
}

void InstanceBased::visit_candidate(std::size_t c, double decay, double cutoff) {
  const std::size_t A = dims_ - state_size_;
  double* z = search_z_.data();
  std::copy_n(&candidate_actions_[c * A], A, &z[state_size_]);
  auto initial = [&](const std::vector<Neighbour>& nn, double* q0) { initial_value(nn, q0); };
  // Every case within tau_k (>= tau_d) of the point is within tau_k of its
  // state: the search's neighbours of the state hold the visit's.
  const std::vector<Neighbour>& near =
      reuse_search_
          ? memory_.visit_among(searched_, z, decay, cutoff, radius_k2_, radius_d2_, parameters_.addition,
                                [&](const Neighbour& n) { return full_distance2(memory_.position(n.id), z, n.d2); },
                                initial)
          : memory_.visit(z, decay, cutoff, radius_k2_, radius_d2_, parameters_.addition,
                          [&](const double* p, const double* q) { return full_distance2(p, q, state_distance2(p, q)); },
                          initial);
  set_traces(near, cutoff);
}

}  // namespace rli
