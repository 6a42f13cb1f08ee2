#include "agents/riccati.h"

#include <Eigen/Eigenvalues>
#include <stdexcept>
#include <vector>

namespace rli {

Eigen::MatrixXd riccati_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                 const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                 const Eigen::MatrixXd& P) {
  return Q + A.transpose() * P + P * A - P * B * R.ldlt().solve(B.transpose()) * P;
}

namespace {

// Solves the Lyapunov equation F^T X + X F + C = 0 by Kronecker vectorisation
// (fine for the small systems of this project).
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& F, const Eigen::MatrixXd& C) {
  const Eigen::Index n = F.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      // vec(F^T X) = (I kron F^T) vec X ; vec(X F) = (F^T kron I) vec X
      L.block(i * n, j * n, n, n) += I(i, j) * F.transpose();
      L.block(i * n, j * n, n, n) += F(j, i) * I;
    }
  const Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(C.data(), n * n);
  Eigen::VectorXd x = L.fullPivLu().solve(-c);
  return Eigen::Map<Eigen::MatrixXd>(x.data(), n, n);
}

}  // namespace

LqrSolution solve_lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                      const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m || R.cols() != m)
    throw std::invalid_argument("solve_lqr: A must be n x n, B n x m, Q n x n, R m x m");
  const Eigen::MatrixXd Rinv_Bt = R.ldlt().solve(B.transpose());
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << A, -B * Rinv_Bt, -Q, -A.transpose();

  Eigen::EigenSolver<Eigen::MatrixXd> es(H);
  if (es.info() != Eigen::Success) throw std::runtime_error("solve_lqr: eigen-decomposition failed");
  std::vector<Eigen::Index> stable;
  for (Eigen::Index i = 0; i < 2 * n; ++i)
    if (es.eigenvalues()(i).real() < 0.0) stable.push_back(i);
  if (static_cast<Eigen::Index>(stable.size()) != n)
    throw std::runtime_error("solve_lqr: the Hamiltonian has no n-dimensional stable subspace");
  Eigen::MatrixXcd X(2 * n, n);
  for (Eigen::Index k = 0; k < n; ++k) X.col(k) = es.eigenvectors().col(stable[static_cast<std::size_t>(k)]);
  const Eigen::MatrixXcd X1 = X.topRows(n), X2 = X.bottomRows(n);
  Eigen::MatrixXd P = (X2 * X1.inverse()).real();
  P = 0.5 * (P + P.transpose());

  // Kleinman iteration: P_{k+1} solves (A - B K_k)^T P + P (A - B K_k) + Q + K_k^T R K_k = 0.
  for (int it = 0; it < 3; ++it) {
    const Eigen::MatrixXd K = Rinv_Bt * P;
    const Eigen::MatrixXd F = A - B * K;
    Eigen::MatrixXd Pn = solve_lyapunov(F, Q + K.transpose() * R * K);
    P = 0.5 * (Pn + Pn.transpose());
  }
  LqrSolution s{P, Rinv_Bt * P, 0.0};
  s.residual = riccati_residual(A, B, Q, R, P).cwiseAbs().maxCoeff();
  if (!P.allFinite()) throw std::runtime_error("solve_lqr: no finite solution");
  return s;
}

}  // namespace rli
