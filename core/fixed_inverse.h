#pragma once
// The inverse of a small fixed-size matrix by Gauss–Jordan elimination with partial
// (row) pivoting, in plain loops the compiler unrolls: no dynamic-size blocked
// kernels for a 7×7 (Eigen's PartialPivLU.inverse() spends most of its time there).
// The order of operations is fixed, so the bits are the same on every machine.

#include <cmath>
#include <utility>

#include <Eigen/Core>

namespace isbs {

/// A⁻¹ for an N×N matrix A. A singular A gives non-finite entries (a division by a
/// zero pivot), which the integrator's step control rejects like any failed step.
template <int N>
Eigen::Matrix<double, N, N> fixed_inverse(Eigen::Matrix<double, N, N> a) {
    Eigen::Matrix<double, N, N> inverse = Eigen::Matrix<double, N, N>::Identity();
    for (int column = 0; column < N; ++column) {
        // The row with the largest |entry| in this column, from the diagonal down.
        int pivot = column;
        for (int row = column + 1; row < N; ++row)
            if (std::fabs(a(row, column)) > std::fabs(a(pivot, column))) pivot = row;
        if (pivot != column) {
            a.row(column).swap(a.row(pivot));
            inverse.row(column).swap(inverse.row(pivot));
        }
        const double scale = 1.0 / a(column, column);
        a.row(column) *= scale;
        inverse.row(column) *= scale;
        for (int row = 0; row < N; ++row) {
            if (row == column) continue;
            const double factor = a(row, column);
            if (factor == 0.0) continue;
            a.row(row) -= factor * a.row(column);
            inverse.row(row) -= factor * inverse.row(column);
        }
    }
    return inverse;
}

}  // namespace isbs
