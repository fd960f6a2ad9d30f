// The axes of the SVG plots (svg_axes.h): bounds from fixed limits and the data,
// 1-2-5 and decade tick choice, tick labels, the mapping of values to pixels; and
// svg_plot.h's nice_ticks, log_ticks and tick_label.

#include "svg_axes.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <utility>

#include "text.h"

namespace isbs {
namespace svg_detail {
namespace {

constexpr double kTickEps = 1e-9;  ///< tolerance in steps (linear) or decades (log)
constexpr double kHuge = 1e300;    ///< linear values are clamped to ±kHuge
constexpr int kMaxExponent = 300;  ///< log values are clamped to 10^±kMaxExponent
constexpr std::size_t kMaxTicks = 1000;
constexpr int kMaxLogTicks = 10;
constexpr double kFar = 1e9;  ///< the farthest a point is placed, in plot sizes, before it is cut

/// 10^k as the double nearest to it (parsed from its decimal form, which rounds
/// correctly), for |k| ≤ 307.
double decade(int k) {
    const std::string text = "1e" + std::to_string(k);
    double value = 1.0;
    std::from_chars(text.data(), text.data() + text.size(), value);
    return value;
}

/// A log axis's label of 10^k: "1" for k = 0, else "1e<k>".
std::string decade_label(int k) { return k == 0 ? "1" : "1e" + std::to_string(k); }

/// A value in scientific notation with up to 12 significant digits, trimmed: "2.5e-5".
std::string scientific_label(double value) {
    std::array<char, 64> buffer{};
    char* end =
        std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::scientific, 11).ptr;
    const std::string text(buffer.data(), end);
    const std::size_t e = text.find('e');
    std::string mantissa = text.substr(0, e);
    while (mantissa.back() == '0') mantissa.pop_back();
    if (mantissa.back() == '.') mantissa.pop_back();
    const std::size_t digits = text[e + 1] == '+' ? e + 2 : e + 1;
    int exponent = 0;
    std::from_chars(text.data() + digits, text.data() + text.size(), exponent);
    return mantissa + "e" + std::to_string(exponent);
}

/// A tick step m·10^e, m ∈ {1, 2, 5}.
struct Step {
    int mantissa = 1;
    int exponent = 0;
    /// k steps; divided by 10^−e when e < 0 (exact up to 10^22) so that ticks are
    /// the doubles nearest to their decimal values.
    double times(double k) const {
        const double km = k * mantissa;
        return exponent >= 0 ? km * decade(exponent) : km / decade(-exponent);
    }
    double size() const { return times(1.0); }
};

/// The multiples of the step in [lo, hi] (within kTickEps steps), at most kMaxTicks.
std::vector<double> multiples_within(double lo, double hi, const Step& step) {
    std::vector<double> ticks;
    const double last = std::floor(hi / step.size() + kTickEps);
    for (double k = std::ceil(lo / step.size() - kTickEps); k <= last && ticks.size() < kMaxTicks; k += 1.0)
        ticks.push_back(step.times(k) + 0.0);  // + 0.0 turns −0 into 0
    return ticks;
}

/// The smallest stride 1, 2, 5, 10, 20, 50, … at which at most max_count multiples
/// of it lie in [first, last].
int decade_stride(int first, int last, int max_count) {
    for (int scale = 1;; scale *= 10)
        for (int m : {1, 2, 5}) {
            const double stride = m * scale;
            const double count = std::floor(last / stride) - std::ceil(first / stride) + 1.0;
            if (count <= max_count) return m * scale;
        }
}

/// m·10^k, m = 2…9, within [lo, hi] (in decades).
std::vector<double> minor_log_ticks(double lo, double hi) {
    std::vector<double> ticks;
    for (int k = static_cast<int>(std::floor(lo)); k < static_cast<int>(std::ceil(hi)); ++k)
        for (int m = 2; m <= 9; ++m) {
            const double position = k + std::log10(m);
            if (position >= lo - kTickEps && position <= hi + kTickEps) ticks.push_back(m * decade(k));
        }
    return ticks;
}

/// How many ticks the step gives the axis: an automatic bound moves out to the
/// step's next multiple, a fixed one stays (ticks only inside it).
double tick_count(const Bounds& b, const Step& step) {
    const double first =
        b.lo_fixed ? std::ceil(b.lo / step.size() - kTickEps) : std::floor(b.lo / step.size() + kTickEps);
    const double last =
        b.hi_fixed ? std::floor(b.hi / step.size() + kTickEps) : std::ceil(b.hi / step.size() - kTickEps);
    return last - first + 1.0;
}

/// The step giving 4 to 8 ticks, as close to target as possible (ties: the smaller
/// step; when no step gives 4–8, the closest count), not below 10^min_exponent.
/// With automatic bounds some step always gives 4–8. b.lo < b.hi, both finite.
Step nice_step(const Bounds& b, int target, int min_exponent) {
    const int base = static_cast<int>(std::floor(std::log10((b.hi - b.lo) / target)));
    Step best{1, std::max(min_exponent, base - 1)};
    double best_score = std::numeric_limits<double>::infinity();
    for (int e = std::max(min_exponent, base - 1); e <= base + 1; ++e)
        for (int m : {1, 2, 5}) {
            const Step step{m, e};
            const double count = tick_count(b, step);
            const double score = std::fabs(count - target) + (count >= 4.0 && count <= 8.0 ? 0.0 : 1e6);
            if (score < best_score) {
                best = step;
                best_score = score;
            }
        }
    return best;
}

/// Whether [lo, hi] is too narrow to draw (relative to its magnitude) or inverted.
bool is_degenerate(double lo, double hi) {
    return hi - lo <= std::max(1e-9 * std::max(std::fabs(lo), std::fabs(hi)), 1e-200);
}

/// A linear range around v: ±10 % (±1 around zero).
std::pair<double, double> widen_linear(double v) {
    const double half = v == 0.0 ? 1.0 : std::max(0.1 * std::fabs(v), 1e-200);
    return {v - half, v + half};
}

/// A log range around v (in decades): ±1 decade.
std::pair<double, double> widen_log(double v) { return {v - 1.0, v + 1.0}; }

/// An axis's fixed bound in axis units, when it gives a usable one.
std::optional<double> fixed_bound(const std::optional<double>& bound, bool logarithmic) {
    if (!bound || !usable(*bound, logarithmic)) return std::nullopt;
    return axis_units(*bound, logarithmic);
}

/// A data range (in data units) in axis units.
Range in_axis_units(const Range& data, bool logarithmic) {
    Range r;
    if (data.empty()) return r;
    r.add(axis_units(data.lo, logarithmic));
    r.add(axis_units(data.hi, logarithmic));
    return r;
}

/// A linear axis: fixed bounds kept, automatic ones moved out to the next tick.
Scale linear_scale(const Axis& axis, const Range& data, int target, int min_exponent) {
    Bounds b = axis_bounds(axis, in_axis_units(data, axis.log));
    const Step step = nice_step(b, target, min_exponent);
    if (!b.lo_fixed) b.lo = step.times(std::floor(b.lo / step.size() + kTickEps));
    if (!b.hi_fixed) b.hi = step.times(std::ceil(b.hi / step.size() - kTickEps));
    Scale s;
    s.lo = b.lo;
    s.hi = b.hi;
    s.major = multiples_within(b.lo, b.hi, step);
    for (double tick : s.major) s.labels.push_back(tick_label(tick));
    return s;
}

/// A log axis: fixed bounds kept, automatic ones moved out to whole decades; the
/// decades labelled (thinned to at most max_labels), minor ticks when none is left out.
Scale log_scale(const Axis& axis, const Range& data, int max_labels) {
    Bounds b = axis_bounds(axis, in_axis_units(data, axis.log));
    if (!b.lo_fixed) b.lo = std::floor(b.lo + kTickEps);
    if (!b.hi_fixed) b.hi = std::ceil(b.hi - kTickEps);
    Scale s;
    s.logarithmic = true;
    s.lo = b.lo;
    s.hi = b.hi;
    const int first = static_cast<int>(std::ceil(b.lo - kTickEps));
    const int last = static_cast<int>(std::floor(b.hi + kTickEps));
    const int stride = decade_stride(first, last, max_labels);
    for (int k = first; k <= last; ++k)
        if (k % stride == 0) {
            s.major.push_back(decade(k));
            s.labels.push_back(decade_label(k));
        }
    if (stride == 1) s.minor = minor_log_ticks(b.lo, b.hi);
    return s;
}

}  // namespace

bool usable(double v, bool logarithmic) { return std::isfinite(v) && (!logarithmic || v > 0.0); }

double axis_units(double v, bool logarithmic) {
    const double limit = static_cast<double>(kMaxExponent);
    return logarithmic ? std::clamp(std::log10(v), -limit, limit) : std::clamp(v, -kHuge, kHuge);
}

Bounds axis_bounds(const Axis& axis, const Range& units) {
    const std::optional<double> fixed_lo = fixed_bound(axis.min, axis.log), fixed_hi = fixed_bound(axis.max, axis.log);
    Bounds b;
    b.lo_fixed = fixed_lo.has_value();
    b.hi_fixed = fixed_hi.has_value();
    if (b.lo_fixed && b.hi_fixed) {
        b.lo = std::min(*fixed_lo, *fixed_hi);
        b.hi = std::max(*fixed_lo, *fixed_hi);
    } else if (b.lo_fixed) {
        b.lo = *fixed_lo;
        b.hi = units.empty() ? b.lo : std::max(b.lo, units.hi);
    } else if (b.hi_fixed) {
        b.hi = *fixed_hi;
        b.lo = units.empty() ? b.hi : std::min(b.hi, units.lo);
    } else if (!units.empty()) {
        b.lo = units.lo;
        b.hi = units.hi;
    }
    if (is_degenerate(b.lo, b.hi)) {
        const double centre = b.lo_fixed ? b.lo : b.hi_fixed ? b.hi : 0.5 * b.lo + 0.5 * b.hi;
        const auto [low, high] = axis.log ? widen_log(centre) : widen_linear(centre);
        const bool both_fixed = b.lo_fixed && b.hi_fixed;
        if (!b.lo_fixed || both_fixed) b.lo = low;
        if (!b.hi_fixed || both_fixed) b.hi = high;
    }
    return b;
}

double Scale::to_px(double v) const {
    const double t = logarithmic && v <= 0.0 ? -kFar : ((logarithmic ? std::log10(v) : v) - lo) / (hi - lo);
    return px_lo + std::clamp(t, -kFar, kFar) * (px_hi - px_lo);
}

Scale make_scale(const Axis& axis, const Range& data, double length_px, bool horizontal, int min_exponent) {
    if (axis.log) return log_scale(axis, data, std::max(2, static_cast<int>(length_px / (horizontal ? 48.0 : 24.0))));
    const int target = std::clamp(static_cast<int>(length_px / (horizontal ? 90.0 : 45.0)), 4, 8);
    return linear_scale(axis, data, target, min_exponent);
}

}  // namespace svg_detail

std::vector<double> nice_ticks(double min, double max, int target_count) {
    if (!std::isfinite(min) || !std::isfinite(max)) return {};
    svg_detail::Range data;
    data.add(min);
    data.add(max);
    return svg_detail::linear_scale(Axis{}, data, std::clamp(target_count, 4, 8), svg_detail::kNoMinExponent).major;
}

std::vector<double> log_ticks(double min, double max) {
    if (!svg_detail::usable(min, true) || !svg_detail::usable(max, true)) return {};
    svg_detail::Range data;
    data.add(min);
    data.add(max);
    return svg_detail::log_scale(Axis{"", true}, data, svg_detail::kMaxLogTicks).major;
}

std::string tick_label(double value) {
    if (!std::isfinite(value)) return "";
    if (value == 0.0) return "0";
    const double magnitude = std::fabs(value);
    if (magnitude < 1e-4 || magnitude >= 1e6) return svg_detail::scientific_label(value);
    return significant_text(value, 12);
}

}  // namespace isbs
