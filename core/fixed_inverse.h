#pragma once
// The inverse of a small fixed-size matrix by Gauss–Jordan elimination with partial
// (row) pivoting, in plain loops the compiler unrolls: no dynamic-size blocked
// kernels for a 7×7. Generic over the number type (a double, or SIMD lanes: each
// lane picks its own pivots, by masks). The order of operations is fixed, so the
// bits are the same on every machine and in every lane.

#include <array>
#include <cstddef>

#include "lanes.h"

namespace isbs {

template <class T, std::size_t N>
using SquareOf = std::array<std::array<T, N>, N>;

/// Exchanges lane `lane` of x and y.
template <class T>
inline void swap_lane(T& x, T& y, int lane) {
    const double held = lanes::lane(x, lane);
    lanes::set_lane(x, lane, lanes::lane(y, lane));
    lanes::set_lane(y, lane, held);
}

/// A⁻¹ for an N×N matrix A (rows). A singular A gives non-finite entries (a division by
/// a zero pivot), which the integrator's step control rejects like any failed step.
template <class T, std::size_t N>
SquareOf<T, N> fixed_inverse(SquareOf<T, N> a) {
    SquareOf<T, N> inverse;
    for (std::size_t row = 0; row < N; ++row)
        for (std::size_t column = 0; column < N; ++column)
            inverse[row][column] = lanes::splat<T>(row == column ? 1.0 : 0.0);
    // Until a lane exchanges rows, row r of the inverse is zero right of max(r, column):
    // the updates skip that part (the same values, fewer operations).
    bool exchanged = false;
    for (std::size_t column = 0; column < N; ++column) {
        // Per lane, the first row with the largest |entry| in this column, from the diagonal down.
        T largest = lanes::abs(a[column][column]);
        T pivot = lanes::splat<T>(static_cast<double>(column));
        for (std::size_t row = column + 1; row < N; ++row) {
            const T magnitude = lanes::abs(a[row][column]);
            const auto larger = magnitude > largest;
            largest = larger ? magnitude : largest;
            pivot = lanes::select<T>(larger, static_cast<double>(row), pivot);
        }
        // Swap rows in the lanes that pivot (rarely any): lane by lane, element by element.
        const auto swaps = pivot != static_cast<double>(column);
        if (lanes::any(swaps)) {
            exchanged = true;
            for (int lane = 0; lane < lanes::kWidth<T>; ++lane) {
                const auto row = static_cast<std::size_t>(lanes::lane(pivot, lane));
                if (row == column) continue;
                for (std::size_t k = 0; k < N; ++k) {
                    swap_lane(a[column][k], a[row][k], lane);
                    swap_lane(inverse[column][k], inverse[row][k], lane);
                }
            }
        }
        // Columns left of `column` are already those of the identity and are not read again.
        const T scale = 1.0 / a[column][column];
        for (std::size_t k = column + 1; k < N; ++k) a[column][k] = a[column][k] * scale;
        const std::size_t filled = exchanged ? N : column + 1;  // columns of the inverse that may be nonzero
        for (std::size_t k = 0; k < filled; ++k) inverse[column][k] = inverse[column][k] * scale;
        for (std::size_t row = 0; row < N; ++row) {
            if (row == column) continue;
            const T factor = a[row][column];
            const auto eliminate = factor != 0.0;
            if (!lanes::any(eliminate)) continue;  // a structural zero in every lane
            for (std::size_t k = column + 1; k < N; ++k)
                a[row][k] = eliminate ? a[row][k] - factor * a[column][k] : a[row][k];
            for (std::size_t k = 0; k < filled; ++k)
                inverse[row][k] = eliminate ? inverse[row][k] - factor * inverse[column][k] : inverse[row][k];
        }
    }
    return inverse;
}

}  // namespace isbs
