#include "agents/case_based.h"

#include "agents/state_action_space.h"
#include "rlinterface/format_number.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rli {

namespace {

constexpr int kMaxActions = 1000;

/// The singular values of the row-major S x S matrix m, by one-sided
/// (Hestenes) Jacobi rotations of its columns: accurate for the small ones
/// too, so a singular metric shows a singular value near zero. Written out
/// because the metrics are 2 x 2 to 4 x 4 and Eigen's SVD templates cost
/// this file most of its compile time.
std::vector<double> singular_values(std::vector<double> m, std::size_t S) {
  auto at = [&](std::size_t i, std::size_t j) -> double& { return m[i * S + j]; };
  for (int sweep = 0; sweep < 60; ++sweep) {
    bool rotated = false;
    for (std::size_t p = 0; p + 1 < S; ++p)
      for (std::size_t q = p + 1; q < S; ++q) {
        double alpha = 0.0, beta = 0.0, gamma = 0.0;
        for (std::size_t i = 0; i < S; ++i) {
          alpha += at(i, p) * at(i, p);
          beta += at(i, q) * at(i, q);
          gamma += at(i, p) * at(i, q);
        }
        if (!(std::abs(gamma) > 1e-15 * std::sqrt(alpha * beta))) continue;
        rotated = true;
        const double zeta = (beta - alpha) / (2.0 * gamma);
        const double t = (zeta >= 0.0 ? 1.0 : -1.0) / (std::abs(zeta) + std::sqrt(1.0 + zeta * zeta));
        const double c = 1.0 / std::sqrt(1.0 + t * t), s = c * t;
        for (std::size_t i = 0; i < S; ++i) {
          const double up = at(i, p), uq = at(i, q);
          at(i, p) = c * up - s * uq;
          at(i, q) = s * up + c * uq;
        }
      }
    if (!rotated) break;
  }
  std::vector<double> sv(S, 0.0);
  for (std::size_t j = 0; j < S; ++j) {
    for (std::size_t i = 0; i < S; ++i) sv[j] += at(i, j) * at(i, j);
    sv[j] = std::sqrt(sv[j]);
  }
  return sv;
}

}  // namespace

std::string to_string(ActionTrace a) { return a == ActionTrace::printed ? "printed" : "gradient"; }

std::string to_string(ActionSpacing a) { return a == ActionSpacing::skewed ? "skewed" : "raw"; }

void CaseBasedParameters::validate() const {
  const auto bad = memory_parameter_out_of_range;
  if (!(rho >= 0.0 && rho <= 1.0)) bad("rho", format_number(rho), "[0, 1]");
  if (actions < 1 || actions > kMaxActions) bad("actions", std::to_string(actions), "1 to " + std::to_string(kMaxActions));
  for (double m : metric)
    if (!std::isfinite(m)) bad("metric", format_number(m), "finite numbers");
  // Trace features are 32-bit: every value index i (N + 1) + j must fit.
  const std::size_t limit = std::min<std::size_t>(kMaxCasesLimit, 0xFFFFFFFEu / static_cast<std::size_t>(actions + 1));
  validate_memory_parameters({{"tau_d", tau_d}, {"tau_kx", tau_kx}, {"tau_ku", tau_ku}}, max_cases, limit);
}

CaseBasedParameters CaseBasedParameters::paper_text() { return text_reading(CaseBasedParameters{}); }

CaseBased::CaseBased(CaseBasedParameters parameters, const StateActionSpace& space)
    : CaseBased(std::move(parameters), space.skewed_ranges(), space.state_size(), space.skewed_candidates(),
                space.action_skewing()) {}

CaseBased::CaseBased(CaseBasedParameters parameters, std::vector<VariableRange> ranges, std::size_t state_size,
                     std::vector<double> candidates, SkewingFunction action_skewing)
    : parameters_(std::move(parameters)), ranges_(std::move(ranges)), state_size_(state_size) {
  parameters_.validate();
  if (state_size_ < 1 || ranges_.size() != state_size_ + 1)
    throw std::invalid_argument("case-based: the point must be the state variables and exactly one action variable");
  if (state_size_ > NeighbourGrid::kMaxDimensions)
    throw std::invalid_argument("case-based: at most " + std::to_string(NeighbourGrid::kMaxDimensions) +
                                " state variables");
  if (candidates.empty()) throw std::invalid_argument("case-based: no candidate actions");
  candidates_ = std::move(candidates);
  actions_ = static_cast<std::size_t>(parameters_.actions);
  stride_ = actions_ + 1;
  const std::size_t S = state_size_;

  metric_ = parameters_.metric;
  if (!metric_.empty()) {
    if (metric_.size() != S * S) {
      std::ostringstream m;
      m << "case-based: metric has " << metric_.size() << " entries; accepted: " << S * S << " (a " << S << "x" << S
        << " matrix, row-major) or none (identity)";
      throw std::invalid_argument(m.str());
    }
    const std::vector<double> sv = singular_values(metric_, S);
    sigma_min_ = *std::min_element(sv.begin(), sv.end());
    if (!(sigma_min_ > 1e-12 * *std::max_element(sv.begin(), sv.end())))
      throw std::invalid_argument("case-based: metric must be a non-singular matrix (its distance would not be a metric)");
  }

  space_ = SearchCoordinates(ranges_, S + 1, parameters_.scaling, parameters_.wrap_periodic);
  kernel_x_ = GaussianKernel(parameters_.kernel, parameters_.tau_kx);
  kernel_u_ = GaussianKernel(parameters_.kernel, parameters_.tau_ku);
  radius_k2_ = squared_radius(parameters_.threshold, parameters_.tau_kx);
  radius_d2_ = squared_radius(parameters_.threshold, parameters_.tau_d);
  // d^x <= r implies |dz| <= r / sigma_min(M): the grid's radius (with a
  // metric, widened by a relative 1e-9 against sigma_min's rounding; a wider
  // grid only looks at more cases, the neighbours it returns are the same).
  std::optional<NeighbourGrid> grid;
  if (parameters_.search == NeighbourSearch::grid)
    grid.emplace(std::sqrt(std::max(radius_k2_, radius_d2_)) / sigma_min_ * (metric_.empty() ? 1.0 : 1.0 + 1e-9),
                 space_.grid_axes(S));
  memory_ = CaseMemory(S, stride_, parameters_.max_cases, std::move(grid));

  // The case actions u_j (approximator coordinates), then in search coordinates.
  const VariableRange& a = ranges_[S];
  if (parameters_.action_spacing == ActionSpacing::skewed) {
    action_positions_ = candidate_actions(parameters_.actions, a.lo, a.hi, parameters_.action_placement);
  } else {
    const double lo = action_skewing.inverse(a.lo), hi = action_skewing.inverse(a.hi);
    action_positions_ = candidate_actions(parameters_.actions, lo, hi, parameters_.action_placement);
    for (double& u : action_positions_) u = action_skewing(u);
  }
  z_.assign(S + 1, 0.0);
  std::vector<double> point(S + 1);
  for (std::size_t k = 0; k < S; ++k) point[k] = ranges_[k].lo;
  auto to_search = [&](double u) {
    point[S] = u;
    space_.map(point.data(), z_.data());
    return z_[S];
  };
  for (double u : action_positions_) action_search_.push_back(to_search(u));
  b_.assign(actions_, 0.0);
  visited_wu_.assign(actions_, 0.0);
  search_z_.assign(S + 1, 0.0);
  searched_.reserve(256);
  reuse_search_ = radius_d2_ <= radius_k2_;
  wu_.assign(actions_, 0.0);
  candidate_weights_.resize(candidates_.size() * actions_);
  for (std::size_t c = 0; c < candidates_.size(); ++c)
    action_weights(to_search(candidates_[c]), &candidate_weights_[c * actions_]);
  weights_.reserve(256);
}

double CaseBased::state_distance2(const double* c, const double* z) const {
  const std::size_t S = state_size_;
  double dz[NeighbourGrid::kMaxDimensions];
  for (std::size_t k = 0; k < S; ++k) dz[k] = space_.difference(k, c[k], z[k]);
  double d2 = 0.0;
  if (metric_.empty()) {
    for (std::size_t k = 0; k < S; ++k) d2 += dz[k] * dz[k];
    return d2;
  }
  for (std::size_t r = 0; r < S; ++r) {  // |M dz|^2 = dz^T M^T M dz (Table 3)
    double y = 0.0;
    for (std::size_t k = 0; k < S; ++k) y += metric_[r * S + k] * dz[k];
    d2 += y * y;
  }
  return d2;
}

void CaseBased::action_weights(double u, double* w) const {
  // K^u(d) / sum K^u (eq. 18), with the smallest d^2 factored out so that
  // far actions cannot underflow the sum to zero.
  const std::size_t S = state_size_;
  double min_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < actions_; ++j) {
    const double d = space_.difference(S, action_search_[j], u);
    w[j] = d * d;
    min_d2 = std::min(min_d2, w[j]);
  }
  double sum = 0.0;
  for (std::size_t j = 0; j < actions_; ++j) {
    w[j] = kernel_u_(w[j] - min_d2);
    sum += w[j];
  }
  for (std::size_t j = 0; j < actions_; ++j) w[j] /= sum;
}

const std::vector<Neighbour>& CaseBased::gather(const double* z, double radius2) {
  return memory_.gather(z, radius2, [&](const double* c, const double* q) { return state_distance2(c, q); });
}

// Search coordinates -> the approximator's, f, and back (map_state).
void CaseBased::remap_states(const std::function<void(double*)>& f) {
  std::vector<double> state(state_size_), z(state_size_ + 1);
  memory_.move_positions([&](double* position) {
    for (std::size_t k = 0; k < state_size_; ++k) state[k] = space_.unmap(k, position[k]);
    f(state.data());
    map_state(state.data(), z.data());
    std::copy_n(z.data(), state_size_, position);
  });
}

void CaseBased::map_state(const double* state, double* z) const {
  std::copy_n(state, state_size_, z);
  z[state_size_] = ranges_[state_size_].lo;
  space_.map(z, z);
}

bool CaseBased::blend(const std::vector<Neighbour>& near, double& a, double* b) const {
  double sum_w = 0.0, sum_a = 0.0;
  std::fill_n(b, actions_, 0.0);
  for (const Neighbour& n : near) {
    const double w = kernel_x_(n.d2);
    const double* v = memory_.values_of(n.id);
    sum_w += w;
    sum_a += w * v[0];
    for (std::size_t j = 0; j < actions_; ++j) b[j] += w * v[1 + j];
  }
  if (!(sum_w > 0.0)) return false;
  a = sum_a / sum_w;
  for (std::size_t j = 0; j < actions_; ++j) b[j] /= sum_w;
  return true;
}

// Eqs. 18-19 summed over the neighbours: (1 - rho) A + rho sum_j w^u_j B_j.
double CaseBased::combine(double a, const double* b, const double* w) const {
  double s = 0.0;
  for (std::size_t j = 0; j < actions_; ++j) s += w[j] * b[j];
  return (1.0 - parameters_.rho) * a + parameters_.rho * s;
}

double CaseBased::value(const double* point) {
  space_.map(point, z_.data());
  double a = 0.0;
  if (!blend(gather(z_.data(), radius_k2_), a, b_.data())) return 0.0;  // NN_q (eq. 17) empty
  action_weights(z_[state_size_], wu_.data());
  return combine(a, b_.data(), wu_.data());
}

void CaseBased::evaluate_candidates(const double* state, double* q) {
  map_state(state, search_z_.data());
  memory_.gather(search_z_.data(), radius_k2_,
                 [&](const double* c, const double* z) { return state_distance2(c, z); }, searched_);
  double a = 0.0;
  if (!blend(searched_, a, b_.data())) {  // NN_q, eq. 17: once for all candidates
    std::fill_n(q, candidates_.size(), 0.0);
    return;
  }
  for (std::size_t c = 0; c < candidates_.size(); ++c)
    q[c] = combine(a, b_.data(), &candidate_weights_[c * actions_]);
}

void CaseBased::evaluate_candidates_naive(const double* state, double* q) {
  std::vector<double> point(state, state + state_size_);
  point.push_back(0.0);
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    point[state_size_] = candidates_[c];
    q[c] = value(point.data());
  }
}

void CaseBased::save(std::ostream& out) const { memory_.save(out, "case_based", {state_size_, actions_}); }

void CaseBased::load(std::istream& in) { memory_.load(in, "case_based", {state_size_, actions_}, "case-based"); }

std::uint32_t CaseBased::add_case(const double* state, double q, std::span<const double> qa) {
  if (qa.size() != actions_) throw std::invalid_argument("case-based: add_case needs one value per case action");
  if (memory_full()) throw std::length_error("case-based: memory is full (max_cases)");
  map_state(state, z_.data());
  std::vector<double> v{q};
  v.insert(v.end(), qa.begin(), qa.end());
  return memory_.append(z_.data(), v.data());
}

void CaseBased::neighbours(const double* state, std::vector<std::uint32_t>& out) {
  out.clear();
  map_state(state, z_.data());
  for (const Neighbour& n : gather(z_.data(), radius_k2_)) out.push_back(n.id);
}

void CaseBased::initial_values(const std::vector<Neighbour>& near, double* v) const {
  // Q_i = A and Q_ij = B_j: the new case alone reproduces the current
  // estimate (eqs. 18-19) at its state, for every action (0 without neighbours).
  if (parameters_.initial_value == NewCaseValue::estimate) blend(near, v[0], v + 1);
}

void CaseBased::set_traces(const std::vector<Neighbour>& near, const double* wu, double cutoff) {
  std::copy_n(wu, actions_, visited_wu_.data());
  const std::size_t n = near.size();
  if (n == 0) return;
  weights_.resize(n);
  double sum_w = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    weights_[j] = kernel_x_(near[j].d2);
    sum_w += weights_[j];
  }
  const double rho = parameters_.rho;
  const bool gradient = parameters_.action_trace == ActionTrace::gradient;
  for (std::size_t m = 0; m < n; ++m) {
    const double wx = weights_[m] / sum_w;
    const auto f = static_cast<std::uint32_t>(near[m].id * stride_);
    memory_.replace_trace(f, (1.0 - rho) * wx, cutoff);  // eq. 22
    for (std::size_t j = 0; j < actions_; ++j)
      memory_.replace_trace(f + 1 + static_cast<std::uint32_t>(j), gradient ? wx * rho * wu[j] : rho * wu[j],
                            cutoff);  // eq. 23
  }
}

void CaseBased::visit(const double* point, double decay, double cutoff) {
  space_.map(point, z_.data());
  // Decay, NN(x, u) within tau_k^x (eq. 17), and a new case when d^x_min > tau_d.
  const std::vector<Neighbour>& near = memory_.visit(
      z_.data(), decay, cutoff, radius_k2_, radius_d2_, parameters_.addition,
      [&](const double* c, const double* q) { return state_distance2(c, q); },
      [&](const std::vector<Neighbour>& nn, double* v) { initial_values(nn, v); });
  action_weights(z_[state_size_], wu_.data());
  set_traces(near, wu_.data(), cutoff);
}

void CaseBased::visit_candidate(std::size_t c, double decay, double cutoff) {
  const double* z = search_z_.data();  // the state; the case distance d^x ignores the action
  auto initial = [&](const std::vector<Neighbour>& nn, double* v) { initial_values(nn, v); };
  // With tau_d <= tau_k^x the search's neighbours of the state are the visit's.
  const std::vector<Neighbour>& near =
      reuse_search_
          ? memory_.visit_among(searched_, z, decay, cutoff, radius_k2_, radius_d2_, parameters_.addition,
                                [](const Neighbour& n) { return n.d2; }, initial)
          : memory_.visit(z, decay, cutoff, radius_k2_, radius_d2_, parameters_.addition,
                          [&](const double* p, const double* q) { return state_distance2(p, q); }, initial);
  set_traces(near, &candidate_weights_[c * actions_], cutoff);
}

double CaseBased::visited_value() {
  double a = 0.0;
  if (!blend(memory_.visited(), a, b_.data())) return 0.0;
  return combine(a, b_.data(), visited_wu_.data());
}

}  // namespace rli
