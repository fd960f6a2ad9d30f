#include "svg_plot.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string_view>
#include <tuple>
#include <utility>

#include "text.h"

namespace isbs {
namespace {

// ------------------------------------------------------------------------ style

/// Okabe & Ito (2008), colour-blind safe, in the order lines and groups use them
/// (their yellow is too light for lines on white and is left out).
constexpr std::array<const char*, 7> kPalette = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                 "#E69F00", "#56B4E9", "#000000"};
constexpr const char* kTextColour = "#222222";
constexpr const char* kMutedColour = "#666666";
constexpr const char* kAxisColour = "#555555";
constexpr const char* kGridColour = "#e6e6e6";
constexpr const char* kMarkerColour = "#D55E00";
constexpr double kThinStroke = 1.5;    ///< grid, axes, ticks
constexpr double kDataStroke = 2.0;    ///< lines, the marker
constexpr double kSwatchStroke = 3.0;  ///< a line in the legend
constexpr double kDotRadius = 3.0;     ///< an isolated point
constexpr double kBandOpacity = 0.2;
constexpr int kTitleFont = 15, kLabelFont = 13, kTickFont = 12, kLegendFont = 12, kNoDataFont = 14;
constexpr double kCharWidthEm = 0.6;  ///< a generous estimate of a system-ui glyph's mean advance

// Layout, in px.
constexpr double kPad = 10.0;  ///< around the canvas
constexpr double kTickLength = 5.0, kMinorTickLength = 3.0;
constexpr double kTickGap = 4.0;  ///< between a tick mark and its label
constexpr double kMinPlotSize = 40.0;
constexpr double kMinRightMargin = 16.0;
constexpr double kLegendRow = 18.0, kSwatchWidth = 18.0, kSwatchGap = 6.0, kEntryGap = 16.0;
constexpr double kMarkerLabelHeight = 16.0;
constexpr double kHeaderGap = 8.0;  ///< between the header and the plot area
constexpr double kClipSlack = 2.0;  ///< the clipPath's reach beyond the plot area: strokes on its edge stay whole
constexpr double kCutSlack = 8.0;   ///< geometry is cut this far outside the plot area
constexpr double kFar = 1e9;        ///< the farthest a point is placed, in plot sizes, before it is cut

// Numbers.
constexpr double kTickEps = 1e-9;  ///< tolerance in steps (linear) or decades (log)
constexpr double kHuge = 1e300;    ///< linear values are clamped to ±kHuge
constexpr int kMaxExponent = 300;  ///< log values are clamped to 10^±kMaxExponent
constexpr int kNoMinExponent = INT_MIN;
constexpr int kMaxBins = 1000;
constexpr std::size_t kMaxTicks = 1000;
constexpr int kMaxLogTicks = 10;

const char* palette(std::size_t i) { return kPalette[i % kPalette.size()]; }

// ------------------------------------------------------------------- text and numbers

/// A coordinate or size: two decimals without trailing zeros, "0" for −0 and for
/// anything rounding to it. A non-finite value (never produced) is written as "0",
/// so that none can reach the SVG.
std::string num(double v) {
    if (!std::isfinite(v)) v = 0.0;
    std::array<char, 400> buffer{};  // fixed notation of DBL_MAX: 309 digits
    char* end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v, std::chars_format::fixed, 2).ptr;
    std::string s(buffer.data(), end);
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

/// Whether a byte starts a UTF-8 code point (is not a continuation byte).
bool starts_code_point(char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }

std::size_t code_points(std::string_view text) {
    return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), starts_code_point));
}

/// The estimated width of a text in px.
double text_width(std::string_view text, int font_px) {
    return static_cast<double>(code_points(text)) * kCharWidthEm * font_px;
}

/// The text XML-escaped; when wider than max_px, cut at a code point and ended
/// with an ellipsis.
std::string fit_text(std::string_view text, double max_px, int font_px) {
    if (text_width(text, font_px) <= max_px) return xml_escape(text);
    const double room = std::floor(max_px / (kCharWidthEm * font_px)) - 1.0;  // code points beside the ellipsis
    const std::size_t keep = room > 0.0 ? static_cast<std::size_t>(room) : 0;
    std::size_t end = 0;
    for (std::size_t seen = 0; end < text.size(); ++end)
        if (starts_code_point(text[end]) && seen++ == keep) break;
    return xml_escape(text.substr(0, end)) + "&#8230;";
}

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

// ----------------------------------------------------------------------- ticks

bool usable(double v, bool logarithmic) { return std::isfinite(v) && (!logarithmic || v > 0.0); }

/// A usable value in axis units: log10 of it clamped to ±kMaxExponent, or the value clamped to ±kHuge.
double axis_units(double v, bool logarithmic) {
    const double limit = static_cast<double>(kMaxExponent);
    return logarithmic ? std::clamp(std::log10(v), -limit, limit) : std::clamp(v, -kHuge, kHuge);
}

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

/// An axis's bounds in axis units, and which of them are fixed by the axis.
struct Bounds {
    double lo = 0.0, hi = 1.0;
    bool lo_fixed = false, hi_fixed = false;
};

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

/// The fixed bounds where given, the data's range (in axis units) elsewhere, or the
/// fallback with neither; a degenerate result is widened on its automatic side(s)
/// (on both when both are fixed). Fixed bounds in the wrong order are swapped.
Bounds resolve_bounds(std::optional<double> fixed_lo, std::optional<double> fixed_hi, const Range& data,
                      std::pair<double, double> fallback, std::pair<double, double> (*widen)(double)) {
    Bounds b;
    b.lo_fixed = fixed_lo.has_value();
    b.hi_fixed = fixed_hi.has_value();
    if (b.lo_fixed && b.hi_fixed) {
        b.lo = std::min(*fixed_lo, *fixed_hi);
        b.hi = std::max(*fixed_lo, *fixed_hi);
    } else if (b.lo_fixed) {
        b.lo = *fixed_lo;
        b.hi = data.empty() ? b.lo : std::max(b.lo, data.hi);
    } else if (b.hi_fixed) {
        b.hi = *fixed_hi;
        b.lo = data.empty() ? b.hi : std::min(b.hi, data.lo);
    } else if (data.empty()) {
        std::tie(b.lo, b.hi) = fallback;
    } else {
        b.lo = data.lo;
        b.hi = data.hi;
    }
    if (is_degenerate(b.lo, b.hi)) {
        const double centre = b.lo_fixed ? b.lo : b.hi_fixed ? b.hi : 0.5 * b.lo + 0.5 * b.hi;
        const auto [low, high] = widen(centre);
        const bool both_fixed = b.lo_fixed && b.hi_fixed;
        if (!b.lo_fixed || both_fixed) b.lo = low;
        if (!b.hi_fixed || both_fixed) b.hi = high;
    }
    return b;
}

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

// ----------------------------------------------------------------------- scales

/// One axis: its domain, where it lies in pixels, and its ticks.
struct Scale {
    bool logarithmic = false;
    double lo = 0.0, hi = 1.0;             ///< domain in axis units (the value, or its log10)
    double px_lo = 0.0, px_hi = 1.0;       ///< pixel positions of lo and hi
    std::vector<double> major{}, minor{};  ///< tick values in data units
    std::vector<std::string> labels{};     ///< of the major ticks

    /// The pixel position of a finite value; on a log axis a value ≤ 0 (log 0 = −∞)
    /// lies far beyond the low end.
    double to_px(double v) const {
        const double t = logarithmic && v <= 0.0 ? -kFar : ((logarithmic ? std::log10(v) : v) - lo) / (hi - lo);
        return px_lo + std::clamp(t, -kFar, kFar) * (px_hi - px_lo);
    }
};

/// A linear axis: fixed bounds kept, automatic ones moved out to the next tick.
Scale linear_scale(const Axis& axis, const Range& data, int target, int min_exponent) {
    Bounds b = resolve_bounds(fixed_bound(axis.min, false), fixed_bound(axis.max, false), in_axis_units(data, false),
                              {0.0, 1.0}, widen_linear);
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
    Bounds b = resolve_bounds(fixed_bound(axis.min, true), fixed_bound(axis.max, true), in_axis_units(data, true),
                              {0.0, 1.0}, widen_log);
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

/// An axis of length_px: a horizontal one gets fewer ticks (its labels are wider).
Scale make_scale(const Axis& axis, const Range& data, double length_px, bool horizontal, int min_exponent) {
    if (axis.log) return log_scale(axis, data, std::max(2, static_cast<int>(length_px / (horizontal ? 48.0 : 24.0))));
    const int target = std::clamp(static_cast<int>(length_px / (horizontal ? 90.0 : 45.0)), 4, 8);
    return linear_scale(axis, data, target, min_exponent);
}

// --------------------------------------------------------------------- geometry

struct Point {
    double x = 0.0, y = 0.0;
    bool operator==(const Point&) const = default;
};
using Path = std::vector<Point>;

/// A rectangle in SVG pixels (y grows downwards: top < bottom).
struct Rect {
    double left = 0.0, top = 0.0, right = 0.0, bottom = 0.0;
    Rect grown(double d) const { return {left - d, top - d, right + d, bottom + d}; }
    bool contains(Point p) const { return p.x >= left && p.x <= right && p.y >= top && p.y <= bottom; }
};

/// The part of segment a–b inside r (Liang–Barsky); an end not cut is returned
/// bit-identical, so that cut segments can be joined again.
std::optional<std::pair<Point, Point>> clip_segment(Point a, Point b, const Rect& r) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    double t0 = 0.0, t1 = 1.0;
    const std::array<std::pair<double, double>, 4> edges = {
        {{-dx, a.x - r.left}, {dx, r.right - a.x}, {-dy, a.y - r.top}, {dy, r.bottom - a.y}}};
    for (const auto& [p, q] : edges) {
        if (p == 0.0) {
            if (q < 0.0) return std::nullopt;
            continue;
        }
        const double t = q / p;
        if (p < 0.0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1) return std::nullopt;
    }
    const Point from = t0 > 0.0 ? Point{a.x + t0 * dx, a.y + t0 * dy} : a;
    const Point to = t1 < 1.0 ? Point{a.x + t1 * dx, a.y + t1 * dy} : b;
    return std::pair{from, to};
}

/// The pieces of a polyline inside r.
std::vector<Path> clip_polyline(const Path& path, const Rect& r) {
    std::vector<Path> pieces;
    Path current;
    const auto flush = [&] {
        if (current.size() >= 2) pieces.push_back(current);
        current.clear();
    };
    for (std::size_t i = 1; i < path.size(); ++i) {
        const auto segment = clip_segment(path[i - 1], path[i], r);
        if (!segment) {
            flush();
            continue;
        }
        if (current.empty() || !(current.back() == segment->first)) {
            flush();
            current.push_back(segment->first);
        }
        current.push_back(segment->second);
    }
    flush();
    return pieces;
}

/// A polygon cut to one side of a vertical (on_x) or horizontal line at `bound`
/// (one Sutherland–Hodgman pass): the side below it when keep_less.
Path clip_half_plane(const Path& polygon, bool on_x, double bound, bool keep_less) {
    const auto coordinate = [on_x](Point p) { return on_x ? p.x : p.y; };
    const auto inside = [&](Point p) { return keep_less ? coordinate(p) <= bound : coordinate(p) >= bound; };
    const auto crossing = [&](Point a, Point b) {
        const double t = (bound - coordinate(a)) / (coordinate(b) - coordinate(a));
        Point p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
        (on_x ? p.x : p.y) = bound;
        return p;
    };
    Path out;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Point previous = polygon[(i + polygon.size() - 1) % polygon.size()], current = polygon[i];
        if (inside(current) != inside(previous)) out.push_back(crossing(previous, current));
        if (inside(current)) out.push_back(current);
    }
    return out;
}

/// A polygon cut to r (the fill is exact for any simple polygon).
Path clip_polygon(Path polygon, const Rect& r) {
    polygon = clip_half_plane(polygon, true, r.left, false);
    polygon = clip_half_plane(polygon, true, r.right, true);
    polygon = clip_half_plane(polygon, false, r.top, false);
    return clip_half_plane(polygon, false, r.bottom, true);
}

/// Whether b lies on the horizontal or vertical segment from a to c.
bool between_on_axis_line(Point a, Point b, Point c) {
    const auto within = [](double u, double v, double w) { return (u <= v && v <= w) || (u >= v && v >= w); };
    if (a.y == b.y && b.y == c.y) return within(a.x, b.x, c.x);
    if (a.x == b.x && b.x == c.x) return within(a.y, b.y, c.y);
    return false;
}

/// The path rounded to the 0.01 px the SVG keeps, without repeated points and
/// without points in the middle of horizontal or vertical runs: the same picture in
/// far fewer numbers for dense step curves.
Path simplified(const Path& path) {
    Path out;
    for (const Point& p : path) {
        const Point q{std::round(p.x * 100.0) / 100.0, std::round(p.y * 100.0) / 100.0};
        if (!out.empty() && out.back() == q) continue;
        if (out.size() >= 2 && between_on_axis_line(out[out.size() - 2], out.back(), q))
            out.back() = q;
        else
            out.push_back(q);
    }
    return out;
}

// -------------------------------------------------------------------- elements

std::string attr(const char* name, double value) { return std::string(" ") + name + "=\"" + num(value) + "\""; }

std::string attr(const char* name, std::string_view text) {
    return std::string(" ") + name + "=\"" + xml_escape(text) + "\"";
}

std::string points_attr(const Path& path) {
    std::string out = " points=\"";
    for (std::size_t i = 0; i < path.size(); ++i) out += (i == 0 ? "" : " ") + num(path[i].x) + "," + num(path[i].y);
    return out + "\"";
}

std::string line_element(Point a, Point b, const char* colour, double width, std::string_view extra = {}) {
    return "<line" + attr("x1", a.x) + attr("y1", a.y) + attr("x2", b.x) + attr("y2", b.y) + attr("stroke", colour) +
           attr("stroke-width", width) + std::string(extra) + "/>";
}

/// A <text> with already escaped content.
std::string text_element(Point at, const std::string& escaped, int font_px, const char* anchor, const char* colour,
                         std::string_view extra = {}) {
    return "<text" + attr("x", at.x) + attr("y", at.y) + attr("font-size", font_px) + attr("text-anchor", anchor) +
           attr("fill", colour) + std::string(extra) + ">" + escaped + "</text>";
}

std::string rect_element(const Rect& r, const char* colour, std::string_view extra = {}) {
    return "<rect" + attr("x", r.left) + attr("y", r.top) + attr("width", r.right - r.left) +
           attr("height", r.bottom - r.top) + attr("fill", colour) + std::string(extra) + "/>";
}

/// The rectangle spanned by two corners, cut to r; nullopt when nothing is left.
std::optional<Rect> cut_rect(Point a, Point b, const Rect& r) {
    const Rect cut{std::max(std::min(a.x, b.x), r.left), std::max(std::min(a.y, b.y), r.top),
                   std::min(std::max(a.x, b.x), r.right), std::min(std::max(a.y, b.y), r.bottom)};
    if (cut.right <= cut.left || cut.bottom <= cut.top) return std::nullopt;
    return cut;
}

// ---------------------------------------------------------------------- layout

/// A piece of SVG and the height it takes.
struct Block {
    std::string svg;
    double height = 0.0;
};

enum class Swatch { line, band, bar };

struct LegendEntry {
    std::string name;
    const char* colour;
    Swatch swatch;
};

/// A legend entry's name: the series's, or "series N" (N from 1) when it has none.
std::string entry_name(const std::string& name, std::size_t index) {
    return name.empty() ? "series " + std::to_string(index + 1) : name;
}

/// The canvas size: finite, within bounds, the default otherwise.
double canvas_size(double requested, double fallback, double smallest) {
    return std::isfinite(requested) ? std::clamp(requested, smallest, 4000.0) : fallback;
}

double canvas_width(const PlotOptions& o) { return canvas_size(o.width_px, 640.0, 240.0); }
double canvas_height(const PlotOptions& o) { return canvas_size(o.height_px, 360.0, 180.0); }

std::string swatch_svg(const LegendEntry& entry, double x, double middle) {
    if (entry.swatch == Swatch::line)
        return line_element({x, middle}, {x + kSwatchWidth, middle}, entry.colour, kSwatchStroke);
    const std::string opacity = entry.swatch == Swatch::band ? attr("fill-opacity", kBandOpacity) : "";
    return rect_element({x, middle - 5.0, x + kSwatchWidth, middle + 5.0}, entry.colour, opacity);
}

/// The legend in rows from `top`, each centred, wrapped to the canvas width.
Block legend_svg(const std::vector<LegendEntry>& entries, double width, double top) {
    const double room = width - 2.0 * kPad;
    const double max_text = room - kSwatchWidth - kSwatchGap;
    std::vector<double> entry_width, row_width;
    std::vector<std::vector<std::size_t>> rows;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        entry_width.push_back(kSwatchWidth + kSwatchGap + std::min(text_width(entries[i].name, kLegendFont), max_text));
        if (rows.empty() || row_width.back() + kEntryGap + entry_width[i] > room) {
            rows.emplace_back();
            row_width.push_back(-kEntryGap);
        }
        rows.back().push_back(i);
        row_width.back() += kEntryGap + entry_width[i];
    }
    Block block{"", static_cast<double>(rows.size()) * kLegendRow};
    for (std::size_t r = 0; r < rows.size(); ++r) {
        double x = 0.5 * (width - row_width[r]);
        const double middle = top + (static_cast<double>(r) + 0.5) * kLegendRow;
        for (std::size_t i : rows[r]) {
            block.svg += swatch_svg(entries[i], x, middle);
            block.svg +=
                text_element({x + kSwatchWidth + kSwatchGap, middle + 4.0},
                             fit_text(entries[i].name, max_text, kLegendFont), kLegendFont, "start", kTextColour);
            x += entry_width[i] + kEntryGap;
        }
    }
    return block;
}

/// The title and, when it has more than one entry, the legend, from the canvas top.
Block header(const std::string& title, const std::vector<LegendEntry>& legend, double width) {
    Block block{"", kPad};
    if (!title.empty()) {
        block.svg += text_element({0.5 * width, kPad + kTitleFont}, fit_text(title, width - 2.0 * kPad, kTitleFont),
                                  kTitleFont, "middle", kTextColour, " font-weight=\"600\"");
        block.height += kTitleFont + 9.0;
    }
    if (legend.size() > 1) {
        const Block rows = legend_svg(legend, width, block.height);
        block.svg += rows.svg;
        block.height += rows.height + 2.0;
    }
    return block;
}

/// The canvas, its plot area and the scales placed on it.
struct Frame {
    double width = 0.0, height = 0.0;
    Rect plot{};
    Scale x{}, y{};
};

double widest_label(const std::vector<std::string>& labels, int font_px) {
    double widest = 0.0;
    for (const std::string& label : labels) widest = std::max(widest, text_width(label, font_px));
    return widest;
}

/// Below the plot area: tick marks, tick labels and the x axis title.
double bottom_margin(const Axis& x) {
    return kTickLength + kTickGap + kTickFont + 6.0 + (x.label.empty() ? 0.0 : kLabelFont + 9.0) + kPad;
}

/// Left of the plot area: the y axis title, tick labels and tick marks.
double left_margin(const Axis& y, const Scale& scale) {
    return kPad + (y.label.empty() ? 0.0 : kLabelFont + 9.0) + widest_label(scale.labels, kTickFont) + kTickGap +
           kTickLength;
}

/// The frame of a plot whose header takes `top` px; without an x range the x axis
/// is categorical (no scale, no ticks).
Frame make_frame(const PlotOptions& o, double top, const Range& y_range, int y_min_exponent,
                 const std::optional<Range>& x_range) {
    Frame f;
    f.width = canvas_width(o);
    f.height = canvas_height(o);
    const double plot_height = std::max(kMinPlotSize, f.height - top - bottom_margin(o.x));
    f.y = make_scale(o.y, y_range, plot_height, false, y_min_exponent);
    const double left = left_margin(o.y, f.y);
    double right = kMinRightMargin;
    if (x_range) {
        f.x = make_scale(o.x, *x_range, std::max(kMinPlotSize, f.width - left - right), true, kNoMinExponent);
        right = std::max(right, 0.5 * widest_label(f.x.labels, kTickFont) + 4.0);
    }
    f.plot = {left, top, std::max(left + kMinPlotSize, f.width - right), top + plot_height};
    f.x.px_lo = f.plot.left;
    f.x.px_hi = f.plot.right;
    f.y.px_lo = f.plot.bottom;
    f.y.px_hi = f.plot.top;
    return f;
}

/// Light grid lines at the major ticks.
std::string grid_svg(const Frame& f) {
    std::string out;
    for (double tick : f.y.major) {
        const double y = f.y.to_px(tick);
        out += line_element({f.plot.left, y}, {f.plot.right, y}, kGridColour, kThinStroke);
    }
    for (double tick : f.x.major) {
        const double x = f.x.to_px(tick);
        out += line_element({x, f.plot.top}, {x, f.plot.bottom}, kGridColour, kThinStroke);
    }
    return out;
}

/// Tick marks and labels of both axes, the axis lines and the axis titles.
std::string axes_svg(const Frame& f, const PlotOptions& o) {
    const Rect& p = f.plot;
    std::string out;
    for (std::size_t i = 0; i < f.y.major.size(); ++i) {
        const double y = f.y.to_px(f.y.major[i]);
        out += line_element({p.left - kTickLength, y}, {p.left, y}, kAxisColour, kThinStroke);
        out += text_element({p.left - kTickLength - kTickGap, y + 4.0}, xml_escape(f.y.labels[i]), kTickFont, "end",
                            kTextColour);
    }
    for (double tick : f.y.minor) {
        const double y = f.y.to_px(tick);
        out += line_element({p.left - kMinorTickLength, y}, {p.left, y}, kAxisColour, kThinStroke);
    }
    for (std::size_t i = 0; i < f.x.major.size(); ++i) {
        const double x = f.x.to_px(f.x.major[i]);
        out += line_element({x, p.bottom}, {x, p.bottom + kTickLength}, kAxisColour, kThinStroke);
        out += text_element({x, p.bottom + kTickLength + kTickGap + kTickFont - 2.0}, xml_escape(f.x.labels[i]),
                            kTickFont, "middle", kTextColour);
    }
    for (double tick : f.x.minor) {
        const double x = f.x.to_px(tick);
        out += line_element({x, p.bottom}, {x, p.bottom + kMinorTickLength}, kAxisColour, kThinStroke);
    }
    out += line_element({p.left, p.top}, {p.left, p.bottom}, kAxisColour, kThinStroke, " stroke-linecap=\"square\"");
    out +=
        line_element({p.left, p.bottom}, {p.right, p.bottom}, kAxisColour, kThinStroke, " stroke-linecap=\"square\"");
    if (!o.x.label.empty())
        out += text_element({0.5 * (p.left + p.right), f.height - kPad - 4.0},
                            fit_text(o.x.label, p.right - p.left, kLabelFont), kLabelFont, "middle", kTextColour);
    if (!o.y.label.empty()) {
        const Point at{kPad + kLabelFont - 1.0, 0.5 * (p.top + p.bottom)};
        out += text_element(at, fit_text(o.y.label, p.bottom - p.top, kLabelFont), kLabelFont, "middle", kTextColour,
                            " transform=\"rotate(-90 " + num(at.x) + " " + num(at.y) + ")\"");
    }
    return out;
}

std::string no_data_svg(const Rect& p) {
    return text_element({0.5 * (p.left + p.right), 0.5 * (p.top + p.bottom) + 5.0}, "no data", kNoDataFont, "middle",
                        kMutedColour);
}

/// The <svg> element: the grid under the data, the data clipped to the plot area,
/// the axes, header and annotations over it. The clipPath's id is a hash of the
/// content, so that plots inlined in one page never share an id unless identical.
std::string assemble(const PlotOptions& o, const Frame& f, const std::string& under, const std::string& data,
                     const std::string& over) {
    const std::string open =
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + num(f.width) + " " + num(f.height) +
        "\" role=\"img\"" + attr("aria-label", o.title.empty() ? "plot" : o.title) + attr("width", f.width) +
        attr("height", f.height) + " style=\"max-width:100%;height:auto\" font-family=\"system-ui, sans-serif\">";
    const std::string clip = rect_element(f.plot.grown(kClipSlack), "#ffffff");
    std::uint64_t hash = kFnvOffsetBasis;
    for (const std::string* part : {&open, &clip, &under, &data, &over}) hash = fnv1a(*part, hash);
    std::array<char, 17> hex{};
    const std::string id =
        "isbs-plot-" + std::string(hex.data(), std::to_chars(hex.data(), hex.data() + hex.size(), hash, 16).ptr);
    return open + "<defs><clipPath id=\"" + id + "\">" + clip + "</clipPath></defs>" + under + "<g clip-path=\"url(#" +
           id + ")\">" + data + "</g>" + over + "</svg>";
}

// ------------------------------------------------------------------------ data

/// Consecutive usable indices [first, last]; in step mode `extends` when the last
/// level reaches on to the next point's x.
struct IndexRun {
    std::size_t first, last;
    bool extends;
};

/// The runs of indices i < n for which usable(i) holds.
template <class Usable>
std::vector<IndexRun> usable_runs(std::size_t n, const Usable& is_usable, const std::vector<double>& x, bool x_log,
                                  bool step) {
    std::vector<IndexRun> runs;
    for (std::size_t i = 0; i < n; ++i) {
        if (!is_usable(i)) continue;
        std::size_t last = i;
        while (last + 1 < n && is_usable(last + 1)) ++last;
        runs.push_back({i, last, step && last + 1 < n && usable(x[last + 1], x_log)});
        i = last;
    }
    return runs;
}

/// A run's points in data units; in step mode (x_i, y_{i−1}) before each point
/// after the first, and (x_{last+1}, y_last) when the run extends.
Path run_path(const IndexRun& run, const std::vector<double>& x, const std::vector<double>& y, bool step) {
    Path path;
    for (std::size_t i = run.first; i <= run.last; ++i) {
        if (step && i > run.first) path.push_back({x[i], y[i - 1]});
        path.push_back({x[i], y[i]});
    }
    if (run.extends) path.push_back({x[run.last + 1], y[run.last]});
    return path;
}

/// A series's drawable runs in data units.
std::vector<Path> series_runs(const Series& s, const PlotOptions& o, bool step) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    const auto is_usable = [&](std::size_t i) { return usable(s.x[i], o.x.log) && usable(s.y[i], o.y.log); };
    std::vector<Path> paths;
    for (const IndexRun& run : usable_runs(n, is_usable, s.x, o.x.log, step))
        paths.push_back(run_path(run, s.x, s.y, step));
    return paths;
}

/// A band's polygons in data units, the upper edge forwards and the lower edge back.
std::vector<Path> band_polygons(const Band& b, const PlotOptions& o, bool step) {
    const std::size_t n = std::min({b.x.size(), b.low.size(), b.high.size()});
    const auto is_usable = [&](std::size_t i) {
        return usable(b.x[i], o.x.log) && usable(b.high[i], o.y.log) && std::isfinite(b.low[i]);
    };
    std::vector<Path> polygons;
    for (const IndexRun& run : usable_runs(n, is_usable, b.x, o.x.log, step)) {
        Path polygon = run_path(run, b.x, b.high, step);
        const Path lower = run_path(run, b.x, b.low, step);
        polygon.insert(polygon.end(), lower.rbegin(), lower.rend());
        polygons.push_back(polygon);
    }
    return polygons;
}

/// Adds the usable coordinates of the paths to the ranges.
void add_to_ranges(const std::vector<Path>& paths, const PlotOptions& o, Range& x, Range& y) {
    for (const Path& path : paths)
        for (const Point& p : path) {
            if (usable(p.x, o.x.log)) x.add(p.x);
            if (usable(p.y, o.y.log)) y.add(p.y);
        }
}

Path to_pixels(const Path& path, const Frame& f) {
    Path pixels;
    for (const Point& p : path) pixels.push_back({f.x.to_px(p.x), f.y.to_px(p.y)});
    return pixels;
}

/// Runs (data units) as polylines cut to `cut`, a single point as a dot.
std::string polylines_svg(const std::vector<Path>& runs, const Frame& f, const Rect& cut, const char* colour) {
    std::string out;
    for (const Path& run : runs) {
        const Path pixels = to_pixels(run, f);
        if (pixels.size() == 1) {
            if (cut.contains(pixels[0]))
                out += "<circle" + attr("cx", pixels[0].x) + attr("cy", pixels[0].y) + attr("r", kDotRadius) +
                       attr("fill", colour) + "/>";
            continue;
        }
        for (const Path& piece : clip_polyline(pixels, cut)) {
            const Path points = simplified(piece);
            if (points.size() < 2) continue;
            out += "<polyline" + points_attr(points) + " fill=\"none\"" + attr("stroke", colour) +
                   attr("stroke-width", kDataStroke) + " stroke-linejoin=\"round\" stroke-linecap=\"round\"/>";
        }
    }
    return out;
}

/// Polygons (data units) cut to `cut`, filled translucently.
std::string polygons_svg(const std::vector<Path>& polygons, const Frame& f, const Rect& cut, const char* colour) {
    std::string out;
    for (const Path& polygon : polygons) {
        const Path points = simplified(clip_polygon(to_pixels(polygon, f), cut));
        if (points.size() < 3) continue;
        out += "<polygon" + points_attr(points) + attr("fill", colour) + attr("fill-opacity", kBandOpacity) +
               " stroke=\"none\"/>";
    }
    return out;
}

/// Counts of values in equal bins, the bins' edges in data units.
struct Bins {
    std::vector<double> edges;
    std::vector<double> counts;
};

/// The usable values counted in equal bins (equal in log10 on a log axis) over the
/// axis's fixed bounds, else over the values' range; no bins without values.
Bins bin_values(const std::vector<double>& values, int bins, const Axis& axis) {
    Range data;
    for (double v : values)
        if (usable(v, axis.log)) data.add(axis_units(v, axis.log));
    Bins out;
    if (data.empty()) return out;
    const Bounds b = resolve_bounds(fixed_bound(axis.min, axis.log), fixed_bound(axis.max, axis.log), data, {0.0, 1.0},
                                    axis.log ? widen_log : widen_linear);
    const auto n = static_cast<std::size_t>(std::clamp(bins, 1, kMaxBins));
    out.counts.assign(n, 0.0);
    for (double v : values) {
        if (!usable(v, axis.log)) continue;
        const double u = axis_units(v, axis.log);
        if (u < b.lo || u > b.hi) continue;
        const double position = (u - b.lo) / (b.hi - b.lo) * static_cast<double>(n);
        out.counts[std::min(n - 1, static_cast<std::size_t>(position))] += 1.0;
    }
    for (std::size_t i = 0; i <= n; ++i) {
        const double u = i == n ? b.hi : b.lo + (b.hi - b.lo) * static_cast<double>(i) / static_cast<double>(n);
        out.edges.push_back(axis.log ? std::pow(10.0, u) : u);
    }
    return out;
}

/// The histogram's bars from the bottom to their counts, one px apart when wide
/// enough, cut to the plot area (not beyond: a bar stops at the axis line).
std::string bars_svg(const Bins& bins, const Frame& f) {
    std::string out;
    for (std::size_t i = 0; i < bins.counts.size(); ++i) {
        if (bins.counts[i] == 0.0) continue;
        double left = f.x.to_px(bins.edges[i]), right = f.x.to_px(bins.edges[i + 1]);
        if (right - left > 3.0) {
            left += 0.5;
            right -= 0.5;
        }
        if (const auto bar = cut_rect({left, f.y.to_px(bins.counts[i])}, {right, f.y.to_px(0.0)}, f.plot))
            out += rect_element(*bar, palette(0));
    }
    return out;
}

/// The marker's label above the plot area, centred on it but kept on the canvas.
std::string marker_label_svg(const Frame& f, double x, const std::string& label) {
    const double half = 0.5 * std::min(text_width(label, kTickFont), f.plot.right - f.plot.left);
    const double centre = std::max(kPad + half, std::min(x, f.width - kPad - half));
    return text_element({centre, f.plot.top - 5.0}, fit_text(label, f.plot.right - f.plot.left, kTickFont), kTickFont,
                        "middle", kTextColour);
}

/// A category's label under its slot; shortened ones carry the full name as a tooltip.
std::string category_label_svg(const std::string& name, double centre, double slot, const Frame& f) {
    const std::string shown = fit_text(name, slot - 4.0, kTickFont);
    const std::string full = xml_escape(name);
    const std::string tooltip = shown == full ? "" : "<title>" + full + "</title>";
    return text_element({centre, f.plot.bottom + kTickLength + kTickGap + kTickFont - 2.0}, tooltip + shown, kTickFont,
                        "middle", kTextColour);
}

}  // namespace

std::vector<double> nice_ticks(double min, double max, int target_count) {
    if (!std::isfinite(min) || !std::isfinite(max)) return {};
    Range data;
    data.add(min);
    data.add(max);
    return linear_scale(Axis{}, data, std::clamp(target_count, 4, 8), kNoMinExponent).major;
}

std::vector<double> log_ticks(double min, double max) {
    if (!usable(min, true) || !usable(max, true)) return {};
    Range data;
    data.add(min);
    data.add(max);
    return log_scale(Axis{"", true}, data, kMaxLogTicks).major;
}

std::string tick_label(double value) {
    if (!std::isfinite(value)) return "";
    if (value == 0.0) return "0";
    const double magnitude = std::fabs(value);
    if (magnitude < 1e-4 || magnitude >= 1e6) return scientific_label(value);
    std::array<char, 64> buffer{};
    char* end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::general, 12).ptr;
    return std::string(buffer.data(), end);
}

std::string line_plot(const PlotOptions& options, const std::vector<Series>& lines, const std::vector<Band>& bands,
                      bool step) {
    std::vector<std::vector<Path>> line_runs, band_shapes;
    Range x_range, y_range;
    for (const Series& s : lines) {
        line_runs.push_back(series_runs(s, options, step));
        add_to_ranges(line_runs.back(), options, x_range, y_range);
    }
    for (const Band& b : bands) {
        band_shapes.push_back(band_polygons(b, options, step));
        add_to_ranges(band_shapes.back(), options, x_range, y_range);
    }

    std::vector<LegendEntry> legend;
    for (std::size_t i = 0; i < std::max(lines.size(), bands.size()); ++i) {
        if (i < lines.size()) legend.push_back({entry_name(lines[i].name, i), palette(i), Swatch::line});
        if (i < bands.size() && !bands[i].name.empty()) legend.push_back({bands[i].name, palette(i), Swatch::band});
    }
    const Block head = header(options.title, legend, canvas_width(options));
    const Frame f = make_frame(options, head.height + kHeaderGap, y_range, kNoMinExponent, x_range);

    const Rect cut = f.plot.grown(kCutSlack);
    std::string data;
    for (std::size_t i = 0; i < band_shapes.size(); ++i) data += polygons_svg(band_shapes[i], f, cut, palette(i));
    for (std::size_t i = 0; i < line_runs.size(); ++i) data += polylines_svg(line_runs[i], f, cut, palette(i));
    std::string over = axes_svg(f, options) + head.svg;
    if (x_range.empty()) over += no_data_svg(f.plot);
    return assemble(options, f, grid_svg(f), data, over);
}

std::string histogram(const PlotOptions& options, const std::vector<double>& values, int bins,
                      const std::optional<double>& marker, const std::string& marker_label) {
    PlotOptions o = options;
    if (o.y.label.empty()) o.y.label = "count";
    const Bins counted = bin_values(values, bins, o.x);
    const bool has_marker = marker && usable(*marker, o.x.log);
    Range x_range, y_range;
    if (!counted.edges.empty()) {
        x_range.add(counted.edges.front());
        x_range.add(counted.edges.back());
    }
    if (has_marker) x_range.add(*marker);
    for (double count : counted.counts)
        if (usable(count, o.y.log)) y_range.add(count);
    if (!counted.counts.empty() && !o.y.log) y_range.add(0.0);  // bars start at zero

    const Block head = header(o.title, {}, canvas_width(o));
    const double label_room = has_marker && !marker_label.empty() ? kMarkerLabelHeight : 0.0;
    const Frame f = make_frame(o, head.height + label_room + kHeaderGap, y_range, 0, x_range);

    std::string data = bars_svg(counted, f);
    std::string over = axes_svg(f, o) + head.svg;
    if (has_marker) {
        const double x = f.x.to_px(*marker);
        if (x >= f.plot.left - kClipSlack && x <= f.plot.right + kClipSlack) {
            data += line_element({x, f.plot.top}, {x, f.plot.bottom}, kMarkerColour, kDataStroke,
                                 " stroke-dasharray=\"6 4\"");
            if (!marker_label.empty()) over += marker_label_svg(f, x, marker_label);
        }
    }
    if (counted.edges.empty()) over += no_data_svg(f.plot);
    return assemble(o, f, grid_svg(f), data, over);
}

std::string bar_chart(const PlotOptions& options, const std::vector<std::string>& categories,
                      const std::vector<Series>& groups) {
    const bool y_log = options.y.log;
    const auto value_at = [&](const Series& g, std::size_t c) -> std::optional<double> {
        if (c >= g.y.size() || !usable(g.y[c], y_log)) return std::nullopt;
        return g.y[c];
    };
    Range y_range;
    for (const Series& g : groups)
        for (std::size_t c = 0; c < categories.size(); ++c)
            if (const auto v = value_at(g, c)) y_range.add(*v);
    if (!y_range.empty() && !y_log) y_range.add(0.0);

    std::vector<LegendEntry> legend;
    for (std::size_t g = 0; g < groups.size(); ++g)
        legend.push_back({entry_name(groups[g].name, g), palette(g), Swatch::bar});
    const Block head = header(options.title, legend, canvas_width(options));
    const Frame f = make_frame(options, head.height + kHeaderGap, y_range, kNoMinExponent, std::nullopt);

    const double slot = (f.plot.right - f.plot.left) / static_cast<double>(std::max<std::size_t>(categories.size(), 1));
    const double bar_width = 0.8 * slot / static_cast<double>(std::max<std::size_t>(groups.size(), 1));
    const double gap = bar_width > 8.0 ? 1.0 : 0.0;
    std::string data, labels;
    for (std::size_t c = 0; c < categories.size(); ++c) {
        const double slot_left = f.plot.left + slot * static_cast<double>(c);
        for (std::size_t g = 0; g < groups.size(); ++g) {
            const auto v = value_at(groups[g], c);
            if (!v) continue;
            const double left = slot_left + 0.1 * slot + bar_width * static_cast<double>(g);
            const Point top{left + gap, f.y.to_px(*v)}, bottom{left + bar_width - gap, f.y.to_px(0.0)};
            if (const auto bar = cut_rect(top, bottom, f.plot))  // bars stop at the axis line
                data += rect_element(*bar, palette(g));
        }
        labels += category_label_svg(categories[c], slot_left + 0.5 * slot, slot, f);
    }
    std::string over;
    if (!y_log && f.y.lo < 0.0 && f.y.hi > 0.0) {
        const double zero = f.y.to_px(0.0);
        over += line_element({f.plot.left, zero}, {f.plot.right, zero}, kAxisColour, kThinStroke);
    }
    over += axes_svg(f, options) + labels + head.svg;
    if (y_range.empty()) over += no_data_svg(f.plot);
    return assemble(options, f, grid_svg(f), data, over);
}

}  // namespace isbs
