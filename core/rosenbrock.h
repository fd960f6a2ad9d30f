#pragma once
// Adaptive Rosenbrock / W-method integrator on fixed-size Eigen matrices.
//
// The integrator owns time within one held-input interval: `advance` integrates
// y' = f(y) over [0, duration] and lands exactly on its end. Its step size is kept
// from one interval to the next. With a W-method, a finite-difference Jacobian and
// the LU factorisation of (I/(γh) − J) are reused for up to `jacobian_max_age`
// steps while h is unchanged (kept as its explicit inverse); a rejected step or `invalidate_jacobian()` (a held
// input switched) forces a fresh one. Nothing here allocates.

#include <algorithm>
#include <cmath>
#include <limits>

#include "fixed_inverse.h"
#include "rosenbrock_tableau.h"
#include "state.h"

namespace isbs {

struct IntegratorSettings {
    const RosenbrockTableau* method = &kRos2;
    double rtol = 1e-2;
    double atol_fraction = 1e-3;      ///< absolute tolerance = atol_fraction × state scale
    int jacobian_max_age = 20;        ///< steps; 1 = fresh Jacobian every step
    double min_step_s = 1e-12;        ///< below this the integration has failed
};

struct IntegratorStats {
    long accepted_steps = 0;
    long rejected_steps = 0;
    long jacobians = 0;
    long factorizations = 0;
    long rhs_evaluations = 0;
};

class RosenbrockIntegrator {
public:
    RosenbrockIntegrator(const IntegratorSettings& settings, const State& scales)
        : settings_(settings), scales_(scales) {}

    /// Integrates y' = f(y) from 0 to `duration`; returns false when it fails
    /// (non-finite state or step-size underflow). `f` maps const State& → State.
    template <class Rhs>
    bool advance(const Rhs& f, State& y, double duration);

    /// The Jacobian no longer describes f (a held input switched).
    void invalidate_jacobian() { jacobian_age_ = kStale; }

    const IntegratorStats& stats() const { return stats_; }

private:
    static constexpr int kStale = std::numeric_limits<int>::max();

    template <class Rhs>
    void refresh_jacobian(const Rhs& f, const State& y, const State& f0);
    void factorize(double h);
    double error_norm(const State& y, const State& y_new, const State& error) const;

    IntegratorSettings settings_;
    State scales_;
    IntegratorStats stats_;
    double step_s_ = 0.0;             ///< the step size the controller proposes next
    StateMatrix jacobian_ = StateMatrix::Zero();
    int jacobian_age_ = kStale;
    StateMatrix inverse_ = StateMatrix::Zero();  ///< (I/(γh) − J)⁻¹
    double factorized_step_s_ = -1.0;
};

/// err^(−1/order): the step-size ratio that would bring the error norm to 1.
inline double step_factor(double err, int order) {
    return order == 2 ? 1.0 / std::sqrt(err) : std::pow(err, -1.0 / order);
}

template <class Rhs>
void RosenbrockIntegrator::refresh_jacobian(const Rhs& f, const State& y, const State& f0) {
    for (int j = 0; j < kStateSize; ++j) {
        const double delta = 1e-7 * std::max(std::fabs(y[j]), scales_[j]);
        State shifted = y;
        shifted[j] += delta;
        jacobian_.col(j) = (f(shifted) - f0) / (shifted[j] - y[j]);
    }
    stats_.rhs_evaluations += kStateSize;
    ++stats_.jacobians;
    jacobian_age_ = 0;
    factorized_step_s_ = -1.0;
}

inline void RosenbrockIntegrator::factorize(double h) {
    const RosenbrockTableau& m = *settings_.method;
    // Stages are solved by multiplying with the explicit inverse: seven independent
    // dot products instead of a serial triangular solve. For a W-method any
    // iteration matrix keeps the order, so rounding in the inverse cannot cost it.
    inverse_ = fixed_inverse<kStateSize>(StateMatrix::Identity() / (m.gamma * h) - jacobian_);
    factorized_step_s_ = h;
    ++stats_.factorizations;
}

inline double RosenbrockIntegrator::error_norm(const State& y, const State& y_new, const State& error) const {
    const State weight = settings_.atol_fraction * scales_ + settings_.rtol * y.cwiseAbs().cwiseMax(y_new.cwiseAbs());
    return std::sqrt((error.cwiseQuotient(weight)).squaredNorm() / kStateSize);
}

template <class Rhs>
bool RosenbrockIntegrator::advance(const Rhs& f, State& y, double duration) {
    const RosenbrockTableau& m = *settings_.method;
    const int max_age = m.w_method ? settings_.jacobian_max_age : 1;
    if (step_s_ <= 0.0 || step_s_ > duration) step_s_ = duration;

    double t = 0.0;
    while (t < duration) {
        // Step size: land exactly on the interval's end, in equal halves when the
        // proposed step would leave a sliver (so the factorisation can be reused).
        const double remaining = duration - t;
        const bool clipped = step_s_ >= remaining * (1.0 - 1e-12);
        double h = clipped ? remaining : step_s_;
        if (!clipped && step_s_ > 0.5 * remaining) h = 0.5 * remaining;

        const State f0 = f(y);
        ++stats_.rhs_evaluations;
        if (jacobian_age_ >= max_age) refresh_jacobian(f, y, f0);
        if (h != factorized_step_s_) factorize(h);

        // Stages.
        State stage[kMaxStages];
        State stage_rate = f0;
        for (int i = 0; i < m.stages; ++i) {
            if (i > 0) {
                bool same_point = m.a[i][i - 1] == 0.0;
                for (int j = 0; j + 1 < i && same_point; ++j) same_point = m.a[i][j] == m.a[i - 1][j];
                if (!same_point) {
                    State point = y;
                    for (int j = 0; j < i; ++j) point += m.a[i][j] * stage[j];
                    stage_rate = f(point);
                    ++stats_.rhs_evaluations;
                }
            }
            State rhs = stage_rate;
            for (int j = 0; j < i; ++j) rhs += (m.c[i][j] / h) * stage[j];
            stage[i].noalias() = inverse_ * rhs;
        }
        State y_new = y;
        State error = State::Zero();
        for (int i = 0; i < m.stages; ++i) {
            y_new += m.m[i] * stage[i];
            error += (m.m[i] - m.m_embedded[i]) * stage[i];
        }

        // Step-size control.
        const double err = error_norm(y, y_new, error);
        const bool finite = std::isfinite(err) && y_new.allFinite();
        const double factor = finite ? std::clamp(0.9 * step_factor(std::max(err, 1e-10), m.order), 0.2, 5.0) : 0.2;
        if (finite && err <= 1.0) {
            y = y_new;
            t = clipped ? duration : t + h;
            ++stats_.accepted_steps;
            ++jacobian_age_;
            // Shrink when asked; grow past a 20 % hysteresis band (an unchanged h
            // keeps the factorisation); a shortened step never shrinks the proposal.
            const bool shortened = h < step_s_;
            if (factor < 1.0)
                step_s_ = std::min(step_s_, h * factor);
            else if (factor > 1.2 || shortened)
                step_s_ = std::max(step_s_, std::min(h * factor, duration));
        } else {
            ++stats_.rejected_steps;
            step_s_ = h * factor;
            if (jacobian_age_ > 0) jacobian_age_ = kStale;
            if (step_s_ < settings_.min_step_s) return false;
        }
    }
    return true;
}

}  // namespace isbs
