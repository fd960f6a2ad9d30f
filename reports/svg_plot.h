#pragma once
// Hand-written SVG plots for the self-contained HTML report: line plots (time traces,
// exceedance curves with a shaded confidence band), histograms and grouped bar charts.
//
// Each function returns one <svg> element to inline in HTML: no XML prolog, no
// script, no external reference (the only href-like reference is the plot's own
// clipPath, url(#…)), the generic font family system-ui, sans-serif. Numbers are
// printed with at most two decimals (tick labels compactly, see tick_label) and are
// always finite, texts are XML-escaped, and the same input gives the same bytes.
//
// Data handling, the same in every plot:
//   - a point with a non-finite coordinate, or one ≤ 0 on a log axis, is skipped
//     (a line breaks there);
//   - an axis without fixed bounds spans the data, widened to the next nice ticks
//     (1-2-5 steps, 4–8 ticks; whole decades on a log axis); fixed bounds are kept
//     as given, swapped when inverted, ignored when not finite (or ≤ 0 on a log
//     axis); a single value is widened to a small range around it;
//   - data outside the axis bounds is clipped (geometrically, to keep the numbers
//     small, and with an SVG clipPath at the plot area's edge);
//   - no usable data gives the axes and a centred "no data".

#include <optional>
#include <string>
#include <vector>

namespace isbs {

/// One line (or, in a bar chart, one group of bars): the points (x[i], y[i]) for
/// i < min(x.size(), y.size()).
struct Series {
    std::string name{};
    std::vector<double> x{}, y{};
};

/// A shaded region from low[i] to high[i] at x[i] (a confidence band), i below the
/// shortest of the three sizes. On a log y axis a low ≤ 0 reaches down past the
/// bottom of the plot (log 0 = −∞); a high that is not usable breaks the band.
struct Band {
    std::vector<double> x{}, low{}, high{};
    std::string name{};  ///< in the legend when not empty
};

/// One axis: its title, linear or log10, and optional fixed bounds (empty: automatic).
struct Axis {
    std::string label{};
    bool log = false;
    std::optional<double> min{}, max{};
};

/// The plot's title, axes and size in CSS pixels (clamped to 240–4000 × 180–4000).
struct PlotOptions {
    std::string title{};
    Axis x{}, y{};
    double width_px = 640, height_px = 360;
};

/// Polylines, one colour each, over the shaded bands (band i has the colour of line
/// i). step = post-step lines (y[i] holds until x[i+1], also when point i+1 itself is
/// skipped), for exceedance curves; it applies to the bands too. A legend of the
/// lines and the named bands is shown when it has more than one entry; a line with
/// an empty name is listed as "series N". An isolated point is drawn as a dot.
std::string line_plot(const PlotOptions& options, const std::vector<Series>& lines, const std::vector<Band>& bands = {},
                      bool step = false);

/// A histogram of the usable values in `bins` equal bins (clamped to 1–1000; equal
/// in log10 on a log x axis) spanning the axis's fixed bounds, or else the values'
/// range; values outside fixed bounds are not counted. The y axis counts the values
/// (integer ticks; titled "count" when options.y.label is empty). A finite marker
/// (e.g. the runway length) is drawn as a dashed vertical line, labelled above the
/// plot area, and an automatic x axis is widened to show it.
std::string histogram(const PlotOptions& options, const std::vector<double>& values, int bins,
                      const std::optional<double>& marker = std::nullopt, const std::string& marker_label = "");

/// Grouped bars: one slot per category, in it one bar per Series (its y[c]; x is not
/// used), from zero (from the bottom on a log y axis; an automatic linear y axis
/// always includes zero). A missing or unusable value leaves a gap. A category name
/// too long for its slot is shortened with an ellipsis. A legend of the groups is
/// shown when there is more than one.
std::string bar_chart(const PlotOptions& options, const std::vector<std::string>& categories,
                      const std::vector<Series>& groups);

/// The ticks of an automatic linear axis over [min, max] (either order): the
/// multiples of a step 1, 2 or 5 × 10^k from the last one ≤ min to the first one ≥
/// max, 4 to 8 of them, as close to target_count as possible (ties: the smaller
/// step). A single value is widened to ±10 % (±1 around zero); bounds are clamped to
/// ±1e300. Empty when min or max is not finite. Ticks are the doubles nearest to
/// their decimal values (0.1, not 3 × 0.1 / 3).
std::vector<double> nice_ticks(double min, double max, int target_count);

/// The ticks of an automatic log axis over [min, max] (either order): the powers of
/// ten from the last one ≤ min to the first one ≥ max (at least two decades around a
/// single value; exponents clamped to ±300), every 2nd, 5th, 10th, … exponent when
/// there would be more than 10. Empty unless min and max are finite and > 0.
std::vector<double> log_ticks(double min, double max);

/// A linear axis's tick label: up to 12 significant digits without trailing zeros
/// ("0", "1500", "0.05", "-2.5"), with an exponent below 1e-4 or from 1e6 in
/// magnitude ("2.5e-5", "1e6"). Empty for a non-finite value. (Log axes label their
/// decades "1e-6", …, "1e-1", "1", "1e1", ….)
std::string tick_label(double value);

}  // namespace isbs
