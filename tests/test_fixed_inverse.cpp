// The fixed-size Gauss–Jordan inverse the integrator factorises with: the identity
// back, agreement with Eigen's LU, pivoting where the diagonal is zero, and a
// non-finite answer for a singular matrix.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <Eigen/LU>

#include "fixed_inverse.h"

using Matrix7 = Eigen::Matrix<double, 7, 7>;

namespace {

Matrix7 fixed_inverse(const Matrix7& a) {
    isbs::SquareOf<double, 7> rows;
    for (std::size_t i = 0; i < 7; ++i)
        for (std::size_t j = 0; j < 7; ++j) rows[i][j] = a(static_cast<int>(i), static_cast<int>(j));
    const isbs::SquareOf<double, 7> inverse = isbs::fixed_inverse<double, 7>(rows);
    Matrix7 result;
    for (std::size_t i = 0; i < 7; ++i)
        for (std::size_t j = 0; j < 7; ++j) result(static_cast<int>(i), static_cast<int>(j)) = inverse[i][j];
    return result;
}

}  // namespace

TEST_CASE("the fixed-size inverse gives the identity back and agrees with Eigen's LU", "[integrator][inverse]") {
    std::mt19937_64 generator(3);
    std::uniform_real_distribution<double> entry(-1.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        Matrix7 a;
        for (int i = 0; i < 7; ++i)
            for (int j = 0; j < 7; ++j) a(i, j) = entry(generator) * std::pow(10.0, (i + j) % 5 - 2);  // scaled rows/columns
        a.diagonal().array() += 3.0;
        const Matrix7 inverse = fixed_inverse(a);
        const double condition = a.norm() * inverse.norm();
        INFO("trial " << trial << ", condition ~" << condition);
        CHECK((a * inverse - Matrix7::Identity()).cwiseAbs().maxCoeff() < 1e-14 * condition);
        const Matrix7 reference = a.partialPivLu().inverse();
        CHECK((inverse - reference).cwiseAbs().maxCoeff() <= 1e-13 * condition * reference.cwiseAbs().maxCoeff());
    }
}

TEST_CASE("the fixed-size inverse pivots past a zero diagonal and flags a singular matrix", "[integrator][inverse]") {
    Matrix7 permutation = Matrix7::Zero();  // a cyclic shift: every diagonal entry is 0
    for (int i = 0; i < 7; ++i) permutation(i, (i + 1) % 7) = 2.0;
    const Matrix7 inverse = fixed_inverse(permutation);
    CHECK((permutation * inverse - Matrix7::Identity()).cwiseAbs().maxCoeff() == 0.0);
    Matrix7 singular = Matrix7::Identity();
    singular(4, 4) = 0.0;
    CHECK_FALSE(fixed_inverse(singular).allFinite());
}
