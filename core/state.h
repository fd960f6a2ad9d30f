#pragma once
// The continuous state of one landing roll (docs/model.md §1), SI units.

#include <array>

#include <Eigen/Core>

namespace isbs {

constexpr int kStateSize = 7;
using State = Eigen::Matrix<double, kStateSize, 1>;
using StateMatrix = Eigen::Matrix<double, kStateSize, kStateSize>;

/// The state in a number type T (a double, or SIMD lanes of W landings: lanes.h), and
/// a 7×7 matrix of T as rows, M[row][column].
template <class T>
using StateOf = std::array<T, kStateSize>;
template <class T>
using MatrixOf = std::array<StateOf<T>, kStateSize>;

inline StateOf<double> to_array(const State& y) {
    StateOf<double> a;
    for (int i = 0; i < kStateSize; ++i) a[static_cast<std::size_t>(i)] = y[i];
    return a;
}
inline State to_state(const StateOf<double>& a) {
    State y;
    for (int i = 0; i < kStateSize; ++i) y[i] = a[static_cast<std::size_t>(i)];
    return y;
}

/// Index of each state in State.
enum StateIndex : int {
    kDistance = 0,        ///< x, distance rolled since touchdown [m]
    kGroundSpeed = 1,     ///< v, aircraft ground speed [m/s]
    kWheelSpeed = 2,      ///< ω, braked wheel angular speed [rad/s]
    kSupplyPressure = 3,  ///< p_s, pump outlet = accumulator = servo P port [Pa]
    kBrakePressure = 4,   ///< p_b, brake actuator chamber [Pa]
    kSpoolPosition = 5,   ///< x_v, servo main spool, normalised to [-1, 1]
    kSwashFraction = 6,   ///< ε, pump displacement fraction [0, 1]
};

/// Column names of the states, in index order, for traces.
inline constexpr const char* kStateNames[kStateSize] = {
    "x_m", "v_mps", "omega_radps", "p_supply_pa", "p_brake_pa", "spool_x", "swash_eps"};

}  // namespace isbs
