#pragma once
/// \file
/// The continuous-time algebraic Riccati equation of section 5.1.1 (eq.\ 28
/// with dP/dt = 0, footnote 9):  Q + A^T P + P A - P B R^-1 B^T P = 0,
/// and the LQR gain K = R^-1 B^T P (eq.\ 27).

#include <Eigen/Core>

namespace rli {

/// The solution of the Riccati equation and the LQR gain it gives (eq. 27).
struct LqrSolution {
  Eigen::MatrixXd P;  ///< value matrix: V(x) = (x - x_d)^T P (x - x_d)
  Eigen::MatrixXd K;  ///< gain: u* = -K (x - x_d) + u_d
  double residual;    ///< max-norm of the Riccati residual at P
};

/// Solves the CARE through the stable invariant subspace of the Hamiltonian
/// matrix [[A, -B R^-1 B^T], [-Q, -A^T]], found with its matrix sign
/// function, then polishes P with three Newton (Kleinman) steps. Throws std::invalid_argument on mismatched sizes and
/// std::runtime_error when no stabilising solution exists.
LqrSolution solve_lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                      const Eigen::MatrixXd& R);

/// The Riccati residual Q + A^T P + P A - P B R^-1 B^T P.
Eigen::MatrixXd riccati_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                 const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                 const Eigen::MatrixXd& P);

}  // namespace rli
