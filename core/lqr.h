#pragma once
// Continuous-time LQR: the stabilising solution P of the algebraic Riccati equation
//   Aᵀ P + P A − P B R⁻¹ Bᵀ P + Q = 0,   K = R⁻¹ Bᵀ P,
// by the matrix-sign-function method (valid for repeated closed-loop poles, where
// an eigenvector method breaks down). Set-up only; allocates.

#include <Eigen/Core>

namespace isbs {

/// Stabilising Riccati solution P; throws std::runtime_error if none is found.
Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

/// LQR gain K = R⁻¹ Bᵀ P (u = −K x).
Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R);

}  // namespace isbs
