#pragma once
// The geometry of the SVG plots (svg_plot.h), internal to them: points, paths and
// rectangles; the paths of a series or a band, broken at unusable points; their
// mapping to pixels; cutting them to a rectangle; and their simplification to the
// 0.01 px the SVG keeps.

#include <optional>
#include <vector>

#include "svg_axes.h"
#include "svg_plot.h"

namespace isbs::svg_detail {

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

/// A series's drawable runs in data units: consecutive usable points (a line breaks
/// at the others); in step mode each level held until the next x, also when the
/// next point itself is not usable.
std::vector<Path> series_runs(const Series& s, const PlotOptions& o, bool step);

/// A band's polygons in data units, the upper edge forwards and the lower edge back,
/// broken like series_runs.
std::vector<Path> band_polygons(const Band& b, const PlotOptions& o, bool step);

/// A path in data units placed in pixels by the two scales.
Path to_pixels(const Path& path, const Scale& x, const Scale& y);

/// The pieces of a polyline inside r.
std::vector<Path> clip_polyline(const Path& path, const Rect& r);

/// A polygon cut to r (the fill is exact for any simple polygon).
Path clip_polygon(Path polygon, const Rect& r);

/// The rectangle spanned by two corners, cut to r; nullopt when nothing is left.
std::optional<Rect> cut_rect(Point a, Point b, const Rect& r);

/// The path rounded to the 0.01 px the SVG keeps, without repeated points and
/// without points in the middle of horizontal or vertical runs: the same picture in
/// far fewer numbers for dense step curves.
Path simplified(const Path& path);

}  // namespace isbs::svg_detail
