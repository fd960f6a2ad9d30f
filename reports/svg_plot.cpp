// The SVG plots of svg_plot.h: their style, the SVG elements, the layout (header,
// legend, frame, grid, axes drawn with their ticks), the data drawn in the plot area,
// and the document that holds it all. Scales and ticks are in svg_axes.h, paths and
// clipping in svg_geometry.h.

#include "svg_plot.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string_view>

#include "svg_axes.h"
#include "svg_geometry.h"
#include "text.h"

namespace isbs {

using namespace svg_detail;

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

constexpr int kMaxBins = 1000;  ///< of a histogram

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

/// Adds the usable coordinates of the paths to the ranges.
void add_to_ranges(const std::vector<Path>& paths, const PlotOptions& o, Range& x, Range& y) {
    for (const Path& path : paths)
        for (const Point& p : path) {
            if (usable(p.x, o.x.log)) x.add(p.x);
            if (usable(p.y, o.y.log)) y.add(p.y);
        }
}

/// Runs (data units) as polylines cut to `cut`, a single point as a dot.
std::string polylines_svg(const std::vector<Path>& runs, const Frame& f, const Rect& cut, const char* colour) {
    std::string out;
    for (const Path& run : runs) {
        const Path pixels = to_pixels(run, f.x, f.y);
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
        const Path points = simplified(clip_polygon(to_pixels(polygon, f.x, f.y), cut));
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
    const Bounds b = axis_bounds(axis, data);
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
