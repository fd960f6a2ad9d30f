#pragma once
// The axes of the SVG plots (svg_plot.h), internal to them: the data's range, an
// axis's bounds, its ticks and tick labels, and where its values lie in pixels.
// svg_axes.cpp also defines svg_plot.h's nice_ticks, log_ticks and tick_label.

#include <algorithm>
#include <climits>
#include <limits>
#include <string>
#include <vector>

#include "svg_plot.h"

namespace isbs::svg_detail {

/// No lower limit on a linear axis's tick step (see make_scale).
inline constexpr int kNoMinExponent = INT_MIN;

/// Whether a value can be placed on an axis: finite, and > 0 on a log axis.
bool usable(double v, bool logarithmic);

/// A usable value in axis units: log10 of it clamped to ±300, or the value clamped to ±1e300.
double axis_units(double v, bool logarithmic);

/// The smallest and the largest of the values added (empty before the first).
struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    bool empty() const { return lo > hi; }
};

/// An axis's bounds in axis units, and which of them are fixed by the axis.
struct Bounds {
    double lo = 0.0, hi = 1.0;
    bool lo_fixed = false, hi_fixed = false;
};

/// The axis's usable fixed bounds where given, the data's range (in axis units)
/// elsewhere, [0, 1] with neither; fixed bounds in the wrong order are swapped, and
/// a degenerate result is widened on its automatic side(s) (on both when both are
/// fixed): ±10 % (±1 around zero) on a linear axis, ±1 decade on a log axis.
Bounds axis_bounds(const Axis& axis, const Range& units);

/// One axis: its domain, where it lies in pixels, and its ticks.
struct Scale {
    bool logarithmic = false;
    double lo = 0.0, hi = 1.0;             ///< domain in axis units (the value, or its log10)
    double px_lo = 0.0, px_hi = 1.0;       ///< pixel positions of lo and hi
    std::vector<double> major{}, minor{};  ///< tick values in data units
    std::vector<std::string> labels{};     ///< of the major ticks

    /// The pixel position of a finite value; on a log axis a value ≤ 0 (log 0 = −∞)
    /// lies far beyond the low end.
    double to_px(double v) const;
};

/// An axis of length_px over the data's range (in data units), not yet placed in
/// pixels: a horizontal one gets fewer ticks (its labels are wider). Fixed bounds
/// are kept, automatic ones move out to the next tick (a linear axis, its step not
/// below 10^min_exponent) or whole decade (a log axis, whose decades are labelled,
/// thinned to fit, with minor ticks when none is left out).
Scale make_scale(const Axis& axis, const Range& data, double length_px, bool horizontal, int min_exponent);

}  // namespace isbs::svg_detail
