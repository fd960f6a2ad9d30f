// The geometry of the SVG plots (svg_geometry.h): the data's paths broken at
// unusable points (step mode too), their mapping to pixels, Liang–Barsky and
// Sutherland–Hodgman cutting to a rectangle, and simplification.

#include "svg_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <utility>

namespace isbs::svg_detail {
namespace {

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

/// Whether b lies on the horizontal or vertical segment from a to c.
bool between_on_axis_line(Point a, Point b, Point c) {
    const auto within = [](double u, double v, double w) { return (u <= v && v <= w) || (u >= v && v >= w); };
    if (a.y == b.y && b.y == c.y) return within(a.x, b.x, c.x);
    if (a.x == b.x && b.x == c.x) return within(a.y, b.y, c.y);
    return false;
}

}  // namespace

std::vector<Path> series_runs(const Series& s, const PlotOptions& o, bool step) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    const auto is_usable = [&](std::size_t i) { return usable(s.x[i], o.x.log) && usable(s.y[i], o.y.log); };
    std::vector<Path> paths;
    for (const IndexRun& run : usable_runs(n, is_usable, s.x, o.x.log, step))
        paths.push_back(run_path(run, s.x, s.y, step));
    return paths;
}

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

Path to_pixels(const Path& path, const Scale& x, const Scale& y) {
    Path pixels;
    for (const Point& p : path) pixels.push_back({x.to_px(p.x), y.to_px(p.y)});
    return pixels;
}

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

Path clip_polygon(Path polygon, const Rect& r) {
    polygon = clip_half_plane(polygon, true, r.left, false);
    polygon = clip_half_plane(polygon, true, r.right, true);
    polygon = clip_half_plane(polygon, false, r.top, false);
    return clip_half_plane(polygon, false, r.bottom, true);
}

std::optional<Rect> cut_rect(Point a, Point b, const Rect& r) {
    const Rect cut{std::max(std::min(a.x, b.x), r.left), std::max(std::min(a.y, b.y), r.top),
                   std::min(std::max(a.x, b.x), r.right), std::min(std::max(a.y, b.y), r.bottom)};
    if (cut.right <= cut.left || cut.bottom <= cut.top) return std::nullopt;
    return cut;
}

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

}  // namespace isbs::svg_detail
