#pragma once
// Adaptive Rosenbrock / W-method integrator, generic over the number type: a double
// for one landing, or SIMD lanes (lanes.h) for W landings at once, each lane with
// its own step size, rejections, Jacobian age and factorisation, chosen by masks so
// that every lane does exactly what the double version does.
//
// The integrator owns time within one held-input interval: `advance` integrates
// y' = f(y) over [0, duration] and lands exactly on its end. Its step size is kept
// from one interval to the next. With a W-method, the Jacobian and the inverse of
// (I/(γh) − J) are reused for up to `jacobian_max_age` steps while h is unchanged;
// a rejected step or `invalidate_jacobian()` (a held input switched) forces a fresh
// one. Nothing here allocates.
//
// A problem provides `StateOf<T> rates(y)`, `jacobian(y, rates_at_y, J)` and
// `kJacobianRhsEvaluations` (what a Jacobian costs in rate evaluations, for the stats).

#include <algorithm>
#include <cmath>
#include <limits>

#include "elementary_exp.h"
#include "fixed_inverse.h"
#include "lanes.h"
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

/// IntegratorStats per lane, as numbers of T (exact integers).
template <class T>
struct IntegratorCountsOf {
    T accepted_steps{}, rejected_steps{}, jacobians{}, factorizations{}, rhs_evaluations{};
};

template <class T>
class Rosenbrock {
public:
    using Mask = lanes::Mask<T>;

    Rosenbrock(const IntegratorSettings& settings, const StateOf<T>& scales) : settings_(settings), scales_(scales) {
        const T zero = lanes::splat<T>(0.0);
        for (auto& row : jacobian_) row.fill(zero);
        inverse_ = jacobian_;
        reset(zero == 0.0, scales);
    }

    /// Integrates y' = f(y) from 0 to `duration` in each lane (a lane with duration 0
    /// stays as it is); true in the lanes that succeeded, false where the integration
    /// failed (non-finite state or step-size underflow).
    template <class Problem>
    Mask advance(const Problem& f, StateOf<T>& y, const T& duration);

    /// The Jacobian no longer describes f in these lanes (a held input switched).
    void invalidate_jacobian(const Mask& where) { jacobian_age_ = where ? stale() : jacobian_age_; }

    /// Starts afresh in these lanes (a new landing), with its state scales.
    void reset(const Mask& where, const StateOf<T>& scales) {
        const T zero = lanes::splat<T>(0.0);
        for (std::size_t i = 0; i < kStateSize; ++i) scales_[i] = where ? scales[i] : scales_[i];
        step_s_ = where ? zero : step_s_;
        jacobian_age_ = where ? stale() : jacobian_age_;
        factorized_step_s_ = where ? lanes::splat<T>(-1.0) : factorized_step_s_;
        for (T* count : {&counts_.accepted_steps, &counts_.rejected_steps, &counts_.jacobians, &counts_.factorizations,
                         &counts_.rhs_evaluations})
            *count = where ? zero : *count;
    }

    /// The stats of lane `lane` since its reset.
    IntegratorStats stats(int lane = 0) const {
        const auto count = [&](const T& c) { return static_cast<long>(lanes::lane(c, lane)); };
        return {count(counts_.accepted_steps), count(counts_.rejected_steps), count(counts_.jacobians),
                count(counts_.factorizations), count(counts_.rhs_evaluations)};
    }

private:
    static T stale() { return lanes::splat<T>(std::numeric_limits<double>::infinity()); }
    static T count_if(const Mask& m) { return lanes::select<T>(m, 1.0, 0.0); }
    T error_norm(const StateOf<T>& y, const StateOf<T>& y_new, const StateOf<T>& error) const;

    IntegratorSettings settings_;
    StateOf<T> scales_;
    IntegratorCountsOf<T> counts_;
    T step_s_ = lanes::splat<T>(0.0);            ///< the step size the controller proposes next
    T jacobian_age_ = stale();                   ///< steps since the Jacobian was evaluated; ∞: stale
    T factorized_step_s_ = lanes::splat<T>(-1.0);  ///< the h of inverse_; −1: none
    MatrixOf<T> jacobian_;
    MatrixOf<T> inverse_;      ///< (I/(γh) − J)⁻¹
};

/// err^(−1/order): the step-size ratio that would bring the error norm to 1.
template <class T>
inline T step_factor(const T& err, int order) {
    return order == 2 ? 1.0 / lanes::sqrt(err) : elementary::pow_positive(err, -1.0 / order);
}

/// ‖error / (atol·scale + rtol·max(|y|, |y_new|))‖ in the root-mean-square norm.
template <class T>
T Rosenbrock<T>::error_norm(const StateOf<T>& y, const StateOf<T>& y_new, const StateOf<T>& error) const {
    T sum = lanes::splat<T>(0.0);
    for (std::size_t i = 0; i < kStateSize; ++i) {
        const T weight = settings_.atol_fraction * scales_[i] +
                         settings_.rtol * lanes::max(lanes::abs(y[i]), lanes::abs(y_new[i]));
        const T scaled = error[i] / weight;
        sum = sum + scaled * scaled;
    }
    return lanes::sqrt(sum / static_cast<double>(kStateSize));
}

template <class T>
template <class Problem>
lanes::Mask<T> Rosenbrock<T>::advance(const Problem& f, StateOf<T>& y, const T& duration) {
    const RosenbrockTableau& m = *settings_.method;
    const double max_age = m.w_method ? settings_.jacobian_max_age : 1;
    T t = lanes::splat<T>(0.0);
    Mask active = t < duration;
    Mask succeeded = active || !active;
    step_s_ = active && (step_s_ <= 0.0 || step_s_ > duration) ? duration : step_s_;

    while (lanes::any(active)) {
        // Step size: land exactly on the interval's end, in equal halves when the
        // proposed step would leave a sliver (so the factorisation can be reused).
        const T remaining = duration - t;
        const Mask clipped = step_s_ >= remaining * (1.0 - 1e-12);
        T h = clipped ? remaining : step_s_;
        h = !clipped && step_s_ > 0.5 * remaining ? 0.5 * remaining : h;

        const StateOf<T> f0 = f.rates(y);
        counts_.rhs_evaluations = counts_.rhs_evaluations + count_if(active);
        const Mask refresh = active && jacobian_age_ >= max_age;
        if (lanes::any(refresh)) {
            MatrixOf<T> fresh;
            f.jacobian(y, f0, fresh);
            for (std::size_t r = 0; r < kStateSize; ++r)
                for (std::size_t c = 0; c < kStateSize; ++c) jacobian_[r][c] = refresh ? fresh[r][c] : jacobian_[r][c];
            jacobian_age_ = refresh ? lanes::splat<T>(0.0) : jacobian_age_;
            factorized_step_s_ = refresh ? lanes::splat<T>(-1.0) : factorized_step_s_;
            counts_.jacobians = counts_.jacobians + count_if(refresh);
            counts_.rhs_evaluations = counts_.rhs_evaluations + static_cast<double>(Problem::kJacobianRhsEvaluations) * count_if(refresh);
        }
        const Mask refactor = active && h != factorized_step_s_;
        if (lanes::any(refactor)) {
            // Stages are solved by multiplying with the explicit inverse: seven independent
            // dot products instead of a serial triangular solve. For a W-method any
            // iteration matrix keeps the order, so rounding in the inverse cannot cost it.
            MatrixOf<T> iteration;
            const T diagonal = 1.0 / (m.gamma * h);
            for (std::size_t r = 0; r < kStateSize; ++r)
                for (std::size_t c = 0; c < kStateSize; ++c)
                    iteration[r][c] = (r == c ? diagonal : lanes::splat<T>(0.0)) - jacobian_[r][c];
            const MatrixOf<T> fresh = fixed_inverse<T, kStateSize>(iteration);
            for (std::size_t r = 0; r < kStateSize; ++r)
                for (std::size_t c = 0; c < kStateSize; ++c) inverse_[r][c] = refactor ? fresh[r][c] : inverse_[r][c];
            factorized_step_s_ = refactor ? h : factorized_step_s_;
            counts_.factorizations = counts_.factorizations + count_if(refactor);
        }

        // Stages.
        StateOf<T> stage[kMaxStages];
        StateOf<T> stage_rate = f0;
        for (int i = 0; i < m.stages; ++i) {
            if (i > 0) {
                bool same_point = m.a[i][i - 1] == 0.0;
                for (int j = 0; j + 1 < i && same_point; ++j) same_point = m.a[i][j] == m.a[i - 1][j];
                if (!same_point) {
                    StateOf<T> point = y;
                    for (int j = 0; j < i; ++j)
                        for (std::size_t k = 0; k < kStateSize; ++k) point[k] = point[k] + m.a[i][j] * stage[j][k];
                    stage_rate = f.rates(point);
                    counts_.rhs_evaluations = counts_.rhs_evaluations + count_if(active);
                }
            }
            StateOf<T> rhs = stage_rate;
            for (int j = 0; j < i; ++j) {
                const T coefficient = m.c[i][j] / h;
                for (std::size_t k = 0; k < kStateSize; ++k) rhs[k] = rhs[k] + coefficient * stage[j][k];
            }
            for (std::size_t r = 0; r < kStateSize; ++r) {
                T dot = inverse_[r][0] * rhs[0];
                for (std::size_t c = 1; c < kStateSize; ++c) dot = dot + inverse_[r][c] * rhs[c];
                stage[i][r] = dot;
            }
        }
        StateOf<T> y_new = y;
        StateOf<T> error;
        error.fill(lanes::splat<T>(0.0));
        for (int i = 0; i < m.stages; ++i)
            for (std::size_t k = 0; k < kStateSize; ++k) {
                y_new[k] = y_new[k] + m.m[i] * stage[i][k];
                error[k] = error[k] + (m.m[i] - m.m_embedded[i]) * stage[i][k];
            }

        // Step-size control.
        const T err = error_norm(y, y_new, error);
        Mask finite = lanes::is_finite(err);
        for (std::size_t k = 0; k < kStateSize; ++k) finite = finite && lanes::is_finite(y_new[k]);
        const T proposed = lanes::clamp(0.9 * step_factor(lanes::max(err, 1e-10), m.order), 0.2, 5.0);
        const T factor = lanes::select<T>(finite, proposed, 0.2);
        const Mask accept = active && finite && err <= 1.0;
        const Mask reject = active && !accept;

        for (std::size_t k = 0; k < kStateSize; ++k) y[k] = accept ? y_new[k] : y[k];
        t = accept ? (clipped ? duration : t + h) : t;
        counts_.accepted_steps = counts_.accepted_steps + count_if(accept);
        jacobian_age_ = accept ? jacobian_age_ + 1.0 : jacobian_age_;
        // Shrink when asked; grow past a 20 % hysteresis band (an unchanged h keeps the
        // factorisation); a shortened step never shrinks the proposal.
        const Mask shortened = h < step_s_;
        const T shrunk = lanes::min(step_s_, h * factor);
        const T grown = lanes::max(step_s_, lanes::min(h * factor, duration));
        const T after_accept = factor < 1.0 ? shrunk : (factor > 1.2 || shortened ? grown : step_s_);
        step_s_ = accept ? after_accept : (reject ? h * factor : step_s_);
        counts_.rejected_steps = counts_.rejected_steps + count_if(reject);
        jacobian_age_ = reject && jacobian_age_ > 0.0 ? stale() : jacobian_age_;

        const Mask failed = reject && step_s_ < settings_.min_step_s;
        succeeded = succeeded && !failed;
        t = failed ? duration : t;
        active = t < duration;
    }
    return succeeded;
}

/// A right-hand side on Eigen states with a finite-difference Jacobian: analytic test
/// problems, and the check of the plant's closed-form Jacobian.
template <class Rhs>
struct FiniteDifferenceProblem {
    const Rhs& f;
    StateOf<double> scales;

    static constexpr int kJacobianRhsEvaluations = kStateSize;

    StateOf<double> rates(const StateOf<double>& y) const { return to_array(f(to_state(y))); }

    /// Forward differences, column j shifted by 1e-7 · max(|y_j|, scale_j).
    void jacobian(const StateOf<double>& y, const StateOf<double>& f0, MatrixOf<double>& J) const {
        for (std::size_t j = 0; j < kStateSize; ++j) {
            StateOf<double> shifted = y;
            shifted[j] += 1e-7 * std::max(std::fabs(y[j]), scales[j]);
            const StateOf<double> f1 = rates(shifted);
            for (std::size_t i = 0; i < kStateSize; ++i) J[i][j] = (f1[i] - f0[i]) / (shifted[j] - y[j]);
        }
    }
};

/// One landing's integrator on Eigen states, for any right-hand side `f(const State&) → State`
/// (finite-difference Jacobian).
class RosenbrockIntegrator {
public:
    RosenbrockIntegrator(const IntegratorSettings& settings, const State& scales)
        : scales_(to_array(scales)), integrator_(settings, scales_) {}

    template <class Rhs>
    bool advance(const Rhs& f, State& y, double duration) {
        StateOf<double> a = to_array(y);
        const bool ok = integrator_.advance(FiniteDifferenceProblem<Rhs>{f, scales_}, a, duration);
        y = to_state(a);
        return ok;
    }

    IntegratorStats stats() const { return integrator_.stats(); }

private:
    StateOf<double> scales_;
    Rosenbrock<double> integrator_;
};

}  // namespace isbs
