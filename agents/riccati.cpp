#include "agents/riccati.h"

#include <cmath>
#include <limits>
#include <string>
#include <stdexcept>
#include <utility>
#include <vector>

// Dense linear algebra on the small systems of this project (n <= a few
// tens) written out by hand: Eigen's general eigen-solver and its LU and
// LDLT templates made this one file a third of `make run`'s compile time
// (doc/PERFORMANCE.md), and nothing here is on the hot path.
namespace rli {

namespace {

/// A row-major n x m matrix.
struct Dense {
  std::size_t rows = 0, cols = 0;
  std::vector<double> a;
  Dense(std::size_t r, std::size_t c) : rows(r), cols(c), a(r * c, 0.0) {}
  double& operator()(std::size_t i, std::size_t j) { return a[i * cols + j]; }
  double operator()(std::size_t i, std::size_t j) const { return a[i * cols + j]; }
};

Dense from_eigen(const Eigen::MatrixXd& m) {
  Dense d(static_cast<std::size_t>(m.rows()), static_cast<std::size_t>(m.cols()));
  for (std::size_t i = 0; i < d.rows; ++i)
    for (std::size_t j = 0; j < d.cols; ++j) d(i, j) = m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  return d;
}

Eigen::MatrixXd to_eigen(const Dense& d) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(d.rows), static_cast<Eigen::Index>(d.cols));
  for (std::size_t i = 0; i < d.rows; ++i)
    for (std::size_t j = 0; j < d.cols; ++j) m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = d(i, j);
  return m;
}

Dense multiply(const Dense& x, const Dense& y) {
  Dense z(x.rows, y.cols);
  for (std::size_t i = 0; i < x.rows; ++i)
    for (std::size_t k = 0; k < x.cols; ++k)
      for (std::size_t j = 0; j < y.cols; ++j) z(i, j) += x(i, k) * y(k, j);
  return z;
}

Dense transpose(const Dense& x) {
  Dense t(x.cols, x.rows);
  for (std::size_t i = 0; i < x.rows; ++i)
    for (std::size_t j = 0; j < x.cols; ++j) t(j, i) = x(i, j);
  return t;
}

/// a x + b y, elementwise.
Dense combine(double a, const Dense& x, double b, const Dense& y) {
  Dense z(x.rows, x.cols);
  for (std::size_t i = 0; i < z.a.size(); ++i) z.a[i] = a * x.a[i] + b * y.a[i];
  return z;
}

Dense identity(std::size_t n) {
  Dense d(n, n);
  for (std::size_t i = 0; i < n; ++i) d(i, i) = 1.0;
  return d;
}

/// Solves M X = Y by Gaussian elimination with partial pivoting; |det M| into
/// *abs_det when asked. Throws std::runtime_error naming `what` when a pivot
/// vanishes (below 1e-300 of M's largest entry); near-singular systems are
/// left to the callers' convergence and residual checks.
Dense solve(Dense m, Dense y, const char* what, double* abs_det = nullptr) {
  const std::size_t n = m.rows;
  double scale = 0.0;
  for (double v : m.a) scale = std::max(scale, std::abs(v));
  double det = 1.0;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t p = k;
    for (std::size_t i = k + 1; i < n; ++i)
      if (std::abs(m(i, k)) > std::abs(m(p, k))) p = i;
    if (!(std::abs(m(p, k)) > 1e-300 * scale)) throw std::runtime_error(std::string("solve_lqr: ") + what);
    if (p != k) {
      for (std::size_t j = 0; j < n; ++j) std::swap(m(k, j), m(p, j));
      for (std::size_t j = 0; j < y.cols; ++j) std::swap(y(k, j), y(p, j));
    }
    det *= std::abs(m(k, k));
    for (std::size_t i = k + 1; i < n; ++i) {
      const double f = m(i, k) / m(k, k);
      if (f == 0.0) continue;
      for (std::size_t j = k; j < n; ++j) m(i, j) -= f * m(k, j);
      for (std::size_t j = 0; j < y.cols; ++j) y(i, j) -= f * y(k, j);
    }
  }
  for (std::size_t k = n; k-- > 0;)
    for (std::size_t j = 0; j < y.cols; ++j) {
      double s = y(k, j);
      for (std::size_t i = k + 1; i < n; ++i) s -= m(k, i) * y(i, j);
      y(k, j) = s / m(k, k);
    }
  if (abs_det) *abs_det = det;
  return y;
}

/// The least-squares solution of M X = Y (M of full column rank, more rows
/// than columns) by Householder QR, which keeps M's conditioning (the
/// normal equations would square it).
Dense least_squares(Dense m, Dense y, const char* what) {
  const std::size_t rows = m.rows, n = m.cols;
  for (std::size_t k = 0; k < n; ++k) {
    double norm = 0.0;
    for (std::size_t i = k; i < rows; ++i) norm += m(i, k) * m(i, k);
    norm = std::sqrt(norm);
    if (!(norm > 0.0)) throw std::runtime_error(std::string("solve_lqr: ") + what);
    const double alpha = m(k, k) > 0.0 ? -norm : norm;
    std::vector<double> v(rows, 0.0);  // the reflector I - 2 v v^T / v^T v
    for (std::size_t i = k; i < rows; ++i) v[i] = m(i, k);
    v[k] -= alpha;
    double vv = 0.0;
    for (std::size_t i = k; i < rows; ++i) vv += v[i] * v[i];
    auto reflect = [&](Dense& x) {
      for (std::size_t j = 0; j < x.cols; ++j) {
        double dot = 0.0;
        for (std::size_t i = k; i < rows; ++i) dot += v[i] * x(i, j);
        const double f = 2.0 * dot / vv;
        for (std::size_t i = k; i < rows; ++i) x(i, j) -= f * v[i];
      }
    };
    reflect(m);
    reflect(y);
  }
  Dense x(n, y.cols);
  for (std::size_t k = n; k-- > 0;)
    for (std::size_t j = 0; j < y.cols; ++j) {
      double s = y(k, j);
      for (std::size_t i = k + 1; i < n; ++i) s -= m(k, i) * x(i, j);
      x(k, j) = s / m(k, k);
    }
  return x;
}

/// The Lyapunov equation F^T X + X F + C = 0, by Kronecker vectorisation
/// (n^2 unknowns; fine for the small systems of this project).
Dense solve_lyapunov(const Dense& F, const Dense& C) {
  const std::size_t n = F.rows;
  // Unknown x[i + j n] = X(i, j): (F^T X + X F)(i, j) = sum_k F(k, i) X(k, j) + X(i, k) F(k, j).
  Dense L(n * n, n * n), c(n * n, 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t row = i + j * n;
      for (std::size_t k = 0; k < n; ++k) {
        L(row, k + j * n) += F(k, i);
        L(row, i + k * n) += F(k, j);
      }
      c(row, 0) = -C(i, j);
    }
  const Dense x = solve(L, c, "the closed loop A - B K is not stable (Lyapunov equation singular)");
  Dense X(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) X(i, j) = x(i + j * n, 0);
  return X;
}

Dense symmetric_part(const Dense& P) { return combine(0.5, P, 0.5, transpose(P)); }

}  // namespace

Eigen::MatrixXd riccati_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                 const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                 const Eigen::MatrixXd& P) {
  const Dense a = from_eigen(A), b = from_eigen(B), p = from_eigen(P);
  const Dense Rinv_Bt = solve(from_eigen(R), transpose(b), "R is singular");
  const Dense at_p = multiply(transpose(a), p), p_a = multiply(p, a);
  const Dense pbrbp = multiply(multiply(p, b), multiply(Rinv_Bt, p));
  Dense r = from_eigen(Q);
  for (std::size_t i = 0; i < r.a.size(); ++i) r.a[i] += at_p.a[i] + p_a.a[i] - pbrbp.a[i];
  return to_eigen(r);
}

LqrSolution solve_lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                      const Eigen::MatrixXd& R) {
  const Eigen::Index n_ = A.rows(), m_ = B.cols();
  if (A.cols() != n_ || B.rows() != n_ || Q.rows() != n_ || Q.cols() != n_ || R.rows() != m_ || R.cols() != m_)
    throw std::invalid_argument("solve_lqr: A must be n x n, B n x m, Q n x n, R m x m");
  const std::size_t n = static_cast<std::size_t>(n_);
  const Dense a = from_eigen(A), b = from_eigen(B), q = from_eigen(Q), r = from_eigen(R);
  const Dense Rinv_Bt = solve(r, transpose(b), "R is singular");

  // The stable invariant subspace of the Hamiltonian H = [[A, -B R^-1 B^T],
  // [-Q, -A^T]] through its matrix sign function W = sign(H) (Newton's
  // iteration Z <- (c Z + (c Z)^-1) / 2 with determinant scaling c): the
  // stabilising P solves [W12; W22 + I] P = -[W11 + I; W21].
  const Dense brb = multiply(b, Rinv_Bt);
  Dense Z(2 * n, 2 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      Z(i, j) = a(i, j);
      Z(i, n + j) = -brb(i, j);
      Z(n + i, j) = -q(i, j);
      Z(n + i, n + j) = -a(j, i);
    }
  const Dense I2 = identity(2 * n);
  bool converged = false;
  double last_change = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 100 && !converged; ++k) {
    double abs_det = 0.0;
    const Dense Zinv = solve(Z, I2, "the Hamiltonian is singular (no stabilising solution)", &abs_det);
    const double c = std::pow(abs_det, -1.0 / static_cast<double>(2 * n));
    const Dense Zn = combine(0.5 * c, Z, 0.5 / c, Zinv);
    double change = 0.0, size = 0.0;
    for (std::size_t i = 0; i < Z.a.size(); ++i) {
      change += std::abs(Zn.a[i] - Z.a[i]);
      size += std::abs(Zn.a[i]);
    }
    Z = Zn;
    // Converged, or stalled at the rounding level (the Kleinman steps below
    // then polish P).
    converged = std::isfinite(change) && (change <= 1e-12 * size || (change <= 1e-6 * size && change >= last_change));
    last_change = change;
  }
  if (!converged)
    throw std::runtime_error(
        "solve_lqr: the sign iteration of the Hamiltonian did not converge: it has eigenvalues on or too near the "
        "imaginary axis (no stabilising solution to working precision; is R far too large?)");
  Dense M(2 * n, n), N(2 * n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      M(i, j) = Z(i, n + j);
      M(n + i, j) = Z(n + i, n + j) + (i == j ? 1.0 : 0.0);
      N(i, j) = -(Z(i, j) + (i == j ? 1.0 : 0.0));
      N(n + i, j) = -Z(n + i, j);
    }
  // The system is 2n x n and consistent: its least-squares solution.
  Dense P = symmetric_part(least_squares(M, N, "the Hamiltonian has no n-dimensional stable subspace"));

  // Kleinman iteration: P_{k+1} solves (A - B K_k)^T P + P (A - B K_k) + Q + K_k^T R K_k = 0.
  for (int it = 0; it < 3; ++it) {
    const Dense K = multiply(Rinv_Bt, P);
    const Dense F = combine(1.0, a, -1.0, multiply(b, K));
    const Dense C = combine(1.0, q, 1.0, multiply(transpose(K), multiply(r, K)));
    P = symmetric_part(solve_lyapunov(F, C));
  }
  for (double v : P.a)
    if (!std::isfinite(v)) throw std::runtime_error("solve_lqr: no finite solution");
  LqrSolution s{to_eigen(P), to_eigen(multiply(Rinv_Bt, P)), 0.0};
  s.residual = riccati_residual(A, B, Q, R, s.P).cwiseAbs().maxCoeff();
  return s;
}

}  // namespace rli
