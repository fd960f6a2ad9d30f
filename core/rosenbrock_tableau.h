#pragma once
// Coefficients of the linearly-implicit Rosenbrock methods isbs integrates with,
// in the transformed form of Hairer & Wanner (Solving ODEs II, §IV.7):
//
//   (I/(γh) − J) U_i = f(y + Σ_{j<i} a_ij U_j) + Σ_{j<i} (c_ij / h) U_j
//   y_{n+1} = y + Σ m_i U_i,      error estimate Σ (m_i − m̂_i) U_i
//
// J may be any matrix for a W-method (its order does not depend on J), which is
// what lets the integrator reuse a Jacobian and its factorisation over many steps.

#include <numbers>
#include <string_view>

namespace isbs {

constexpr int kMaxStages = 3;

struct RosenbrockTableau {
    std::string_view name;
    int stages;
    int order;          ///< order of y_{n+1}; the embedded solution has order − 1
    bool w_method;      ///< order holds for any J: Jacobian reuse is safe
    double gamma;
    double a[kMaxStages][kMaxStages];
    double c[kMaxStages][kMaxStages];
    double m[kMaxStages];
    double m_embedded[kMaxStages];
};

namespace tableau_detail {
inline constexpr double kRos2Gamma = 1.0 + 1.0 / std::numbers::sqrt2;
}

/// ROS2 (Verwer, Spee, Blom & Hundsdorfer 1999): two stages, order 2 for any J,
/// L-stable, embedded order 1. In its original form
/// (I − γhJ) k1 = f(y), (I − γhJ) k2 = f(y + h k1) − 2 k1, y⁺ = y + h(3 k1 + k2)/2.
inline constexpr RosenbrockTableau kRos2{
    "ros2",
    2,
    2,
    true,
    tableau_detail::kRos2Gamma,
    {{0, 0, 0}, {1.0 / tableau_detail::kRos2Gamma, 0, 0}, {0, 0, 0}},
    {{0, 0, 0}, {-2.0 / tableau_detail::kRos2Gamma, 0, 0}, {0, 0, 0}},
    {1.5 / tableau_detail::kRos2Gamma, 0.5 / tableau_detail::kRos2Gamma, 0},
    {1.0 / tableau_detail::kRos2Gamma, 0, 0},
};

/// ROS3P (Lang & Verwer 2001): three stages, order 3 with the exact Jacobian,
/// embedded order 2, γ = 1/2 + √3/6. Used as the tight-tolerance reference.
inline constexpr RosenbrockTableau kRos3p{
    "ros3p",
    3,
    3,
    false,
    7.886751345948129e-01,
    {{0, 0, 0}, {1.267949192431123, 0, 0}, {1.267949192431123, 0, 0}},
    {{0, 0, 0}, {-1.607695154586736, 0, 0}, {-3.464101615137755, -1.732050807568877, 0}},
    {2.0, 5.773502691896258e-01, 4.226497308103742e-01},
    {2.113248654051871, 1.0, 4.226497308103742e-01},
};

}  // namespace isbs
