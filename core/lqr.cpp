#include "lqr.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <Eigen/QR>

namespace isbs {

Eigen::MatrixXd solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R) {
    const Eigen::Index n = A.rows();
    const Eigen::MatrixXd G = B * R.ldlt().solve(B.transpose());

    // Hamiltonian H = [A, −G; −Q, −Aᵀ]; its stable invariant subspace is spanned by [I; P].
    Eigen::MatrixXd H(2 * n, 2 * n);
    H << A, -G, -Q, -A.transpose();

    // sign(H) by the scaled Newton iteration Z ← (Z/c + c Z⁻¹)/2, c = |det Z|^(1/2n).
    Eigen::MatrixXd Z = H;
    bool converged = false;
    for (int iteration = 0; iteration < 100 && !converged; ++iteration) {
        const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
        const double det = std::fabs(lu.determinant());
        if (!(det > 0.0) || !std::isfinite(det))
            throw std::runtime_error("Riccati equation: Hamiltonian has eigenvalues on the imaginary axis");
        const double c = std::pow(det, 1.0 / static_cast<double>(2 * n));
        const Eigen::MatrixXd next = 0.5 * (Z / c + c * lu.inverse());
        converged = (next - Z).norm() <= 1e-13 * next.norm();
        Z = next;
    }
    if (!converged) throw std::runtime_error("Riccati equation: sign iteration did not converge");

    // (sign(H) + I) [I; P] = 0  →  [W12; W22 + I] P = −[W11 + I; W21].
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd lhs(2 * n, n), rhs(2 * n, n);
    lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + I;
    rhs << -(Z.topLeftCorner(n, n) + I), -Z.bottomLeftCorner(n, n);
    const Eigen::MatrixXd P = lhs.colPivHouseholderQr().solve(rhs);
    return 0.5 * (P + P.transpose());
}

Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R) {
    return R.ldlt().solve(B.transpose() * solve_care(A, B, Q, R));
}

}  // namespace isbs
