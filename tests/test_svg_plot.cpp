// reports/svg_plot.h: tick selection and labels, and the SVG of every kind of plot:
// well-formed (a small stack-based checker below), deterministic, self-contained,
// finite two-decimal numbers, escaped text, clipped and skipped data, empty data.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cctype>
#include <cmath>
#include <limits>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "svg_plot.h"

namespace {

using isbs::Axis;
using isbs::Band;
using isbs::PlotOptions;
using isbs::Series;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::size_t count(const std::string& text, const std::string& part) {
    std::size_t n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++n;
    return n;
}

/// Whether a reference starts at text[at] ('&'): a predefined entity or a numeric one.
bool valid_reference(const std::string& text, std::size_t at) {
    const std::size_t end = text.find(';', at);
    if (end == std::string::npos || end - at > 10) return false;
    const std::string name = text.substr(at + 1, end - at - 1);
    static const std::set<std::string> entities = {"amp", "lt", "gt", "quot", "apos"};
    if (entities.count(name) == 1) return true;
    if (name.size() < 2 || name[0] != '#') return false;
    for (std::size_t i = 1; i < name.size(); ++i)
        if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
    return true;
}

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == ':' || c == '_'; }

/// Why the text is not one well-formed XML element (tags balanced and nested, each
/// attribute once and double-quoted, no raw '<' or '>' in text or values, known
/// references only), or "" when it is.
std::string xml_error(const std::string& s) {
    std::vector<std::string> open;
    bool root_done = false;
    std::size_t i = 0;
    while (i < s.size()) {
        if (s[i] != '<') {
            if (open.empty()) return "text outside the root at " + std::to_string(i);
            if (s[i] == '>') return "raw '>' at " + std::to_string(i);
            if (s[i] == '&' && !valid_reference(s, i)) return "bad reference at " + std::to_string(i);
            ++i;
            continue;
        }
        if (root_done) return "a second root element at " + std::to_string(i);
        const bool closing = i + 1 < s.size() && s[i + 1] == '/';
        std::size_t j = i + (closing ? 2 : 1);
        const std::size_t name_start = j;
        while (j < s.size() && name_char(s[j])) ++j;
        const std::string name = s.substr(name_start, j - name_start);
        if (name.empty()) return "a tag without a name at " + std::to_string(i);
        if (closing) {
            if (j >= s.size() || s[j] != '>') return "bad closing tag " + name;
            if (open.empty() || open.back() != name) return "</" + name + "> does not match";
            open.pop_back();
            root_done = open.empty();
            i = j + 1;
            continue;
        }
        std::set<std::string> attributes;
        for (;;) {
            if (j >= s.size()) return "unterminated tag " + name;
            if (s.compare(j, 2, "/>") == 0) {
                j += 2;
                root_done = open.empty();
                break;
            }
            if (s[j] == '>') {
                open.push_back(name);
                ++j;
                break;
            }
            if (s[j] != ' ') return "no space before an attribute of " + name;
            ++j;
            const std::size_t attribute_start = j;
            while (j < s.size() && name_char(s[j])) ++j;
            const std::string attribute = s.substr(attribute_start, j - attribute_start);
            if (attribute.empty() || s.compare(j, 2, "=\"") != 0) return "unquoted attribute in " + name;
            if (!attributes.insert(attribute).second) return "duplicate attribute " + attribute;
            const std::size_t value_end = s.find('"', j + 2);
            if (value_end == std::string::npos) return "unterminated value of " + attribute;
            for (std::size_t k = j + 2; k < value_end; ++k) {
                if (s[k] == '<' || s[k] == '>') return "raw '<' or '>' in " + attribute;
                if (s[k] == '&' && !valid_reference(s, k)) return "bad reference in " + attribute;
            }
            j = value_end + 1;
        }
        i = j;
    }
    if (!open.empty()) return "unclosed <" + open.back() + ">";
    return root_done ? "" : "no element";
}

/// The values of every attribute `name` (exact name, preceded by a space).
std::vector<std::string> attribute_values(const std::string& svg, const std::string& name) {
    std::vector<std::string> values;
    const std::string key = " " + name + "=\"";
    for (std::size_t at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
        const std::size_t start = at + key.size();
        values.push_back(svg.substr(start, svg.find('"', start) - start));
    }
    return values;
}

/// The numbers of a points="" value, as (x, y) pairs.
std::vector<std::pair<double, double>> parse_points(const std::string& value) {
    std::vector<std::pair<double, double>> points;
    std::size_t at = 0;
    while (at < value.size()) {
        const std::size_t comma = value.find(',', at);
        std::size_t end = value.find(' ', comma);
        if (end == std::string::npos) end = value.size();
        points.emplace_back(std::stod(value.substr(at, comma - at)),
                            std::stod(value.substr(comma + 1, end - comma - 1)));
        at = end + 1;
    }
    return points;
}

std::vector<std::vector<std::pair<double, double>>> polylines(const std::string& svg) {
    std::vector<std::vector<std::pair<double, double>>> lines;
    for (std::size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) {
        const std::string element = svg.substr(at, svg.find("/>", at) - at);
        lines.push_back(parse_points(attribute_values(element, "points").at(0)));
    }
    return lines;
}

/// The clipPath's rectangle: the plot area grown by 2 px.
struct ClipRect {
    double left, top, right, bottom;
};

ClipRect clip_rect(const std::string& svg) {
    const std::size_t at = svg.find("<clipPath");
    const std::string rect = svg.substr(svg.find("<rect", at), svg.find("/>", at) - svg.find("<rect", at));
    const double x = std::stod(attribute_values(rect, "x").at(0)), y = std::stod(attribute_values(rect, "y").at(0));
    return {x, y, x + std::stod(attribute_values(rect, "width").at(0)),
            y + std::stod(attribute_values(rect, "height").at(0))};
}

/// Every check that holds for any plot.
void check_plot(const std::string& svg) {
    INFO(svg.substr(0, 400));
    CHECK(xml_error(svg) == "");
    CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 ", 0) == 0);
    CHECK(svg.find("role=\"img\" aria-label=\"") != std::string::npos);
    CHECK(svg.find("font-family=\"system-ui, sans-serif\"") != std::string::npos);
    CHECK(svg.substr(svg.size() - 6) == "</svg>");
    CHECK(svg.find("<?xml") == std::string::npos);
    CHECK(svg.find("<script") == std::string::npos);

    std::string lower = svg;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    CHECK(lower.find("nan") == std::string::npos);
    CHECK(lower.find("inf") == std::string::npos);

    // Self-contained: the namespace is the only http, references only to #ids.
    CHECK(count(svg, "http") == 1);
    CHECK(svg.find("href") == std::string::npos);
    CHECK(count(svg, "url(") == count(svg, "url(#"));
    CHECK(count(svg, "url(#") == 1);
    CHECK(count(svg, "<clipPath id=\"") == 1);

    // Numbers: finite, at most two decimals, no exponent.
    const std::regex number(R"(-?[0-9]+(\.[0-9]{1,2})?)");
    for (const char* name : {"x", "y", "x1", "y1", "x2", "y2", "width", "height", "cx", "cy", "r", "stroke-width",
                             "font-size", "fill-opacity"})
        for (const std::string& value : attribute_values(svg, name)) {
            INFO(name << "=\"" << value << "\"");
            CHECK(std::regex_match(value, number));
        }
    for (const std::string& value : attribute_values(svg, "points"))
        for (const auto& [x, y] : parse_points(value)) CHECK((std::isfinite(x) && std::isfinite(y)));
    const std::regex points_format(
        R"(-?[0-9]+(\.[0-9]{1,2})?,-?[0-9]+(\.[0-9]{1,2})?( -?[0-9]+(\.[0-9]{1,2})?,-?[0-9]+(\.[0-9]{1,2})?)*)");
    for (const std::string& value : attribute_values(svg, "points")) CHECK(std::regex_match(value, points_format));

    // Style: readable fonts, visible strokes.
    for (const std::string& size : attribute_values(svg, "font-size")) CHECK(std::stod(size) >= 11.0);
    for (const std::string& width : attribute_values(svg, "stroke-width")) CHECK(std::stod(width) >= 1.5);
}

PlotOptions options(const std::string& title = "title", Axis x = {"x"}, Axis y = {"y"}) { return {title, x, y}; }

std::vector<std::string> all_kinds_of_plot() {
    const Series a{"a", {0, 1, 2, 3}, {1, 0.5, 0.25, 0.125}}, b{"b", {0, 1, 2, 3}, {2, 1, 0.5, 0.25}};
    const Band band{{0, 1, 2, 3}, {0.5, 0.2, 0.0, 0.05}, {1, 0.8, 0.4, 0.3}, "band"};
    return {
        isbs::line_plot(options(), {a}),
        isbs::line_plot(options("two", {"t"}, {"v"}), {a, b}),
        isbs::line_plot(options("exceedance", {"d"}, {"P", true}), {a, b}, {band}, true),
        isbs::histogram(options("hist"), {1, 2, 2, 3, 3, 3, 4, 4, 5}, 5, 6.0, "limit"),
        isbs::histogram(options("log hist", {"x", true}), {1, 10, 100, 1000, 50}, 8),
        isbs::bar_chart(options("bars"), {"one", "two", "three"}, {{"g1", {}, {1, 2, 3}}, {"g2", {}, {3, -1, 2}}}),
        isbs::bar_chart(options("log bars", {"c"}, {"p", true}), {"one", "two"}, {{"g", {}, {1e-6, 0.01}}}),
        isbs::line_plot(options("empty"), {}),
        isbs::histogram(options("empty"), {}, 10),
        isbs::bar_chart(options("empty"), {}, {}),
    };
}

}  // namespace

TEST_CASE("nice_ticks: 0-1293 gives steps of 200 up to 1400", "[svg_plot]") {
    CHECK(isbs::nice_ticks(0.0, 1293.0, 6) == std::vector<double>{0, 200, 400, 600, 800, 1000, 1200, 1400});
    CHECK(isbs::nice_ticks(1293.0, 0.0, 6) == isbs::nice_ticks(0.0, 1293.0, 6));
    CHECK(isbs::nice_ticks(0.0, 1293.0, 4) == std::vector<double>{0, 500, 1000, 1500});
}

TEST_CASE("nice_ticks: small decimals are the doubles nearest to their decimal values", "[svg_plot]") {
    CHECK(isbs::nice_ticks(0.001, 0.0037, 6) ==
          std::vector<double>{0.001, 0.0015, 0.002, 0.0025, 0.003, 0.0035, 0.004});
    const std::vector<double> ticks = isbs::nice_ticks(0.0, 0.3, 6);
    REQUIRE(ticks.size() == 7);
    CHECK(ticks[2] == 0.1);
    CHECK(ticks[6] == 0.3);
}

TEST_CASE("nice_ticks: negative and straddling ranges", "[svg_plot]") {
    CHECK(isbs::nice_ticks(-37.0, -3.0, 6) == std::vector<double>{-40, -30, -20, -10, 0});
    const std::vector<double> symmetric = isbs::nice_ticks(-1.0, 1.0, 6);
    CHECK(symmetric == std::vector<double>{-1, -0.5, 0, 0.5, 1});
    CHECK_FALSE(std::signbit(symmetric[2]));  // 0, not −0
    CHECK(isbs::nice_ticks(-0.03, 0.4, 5) == std::vector<double>{-0.1, 0, 0.1, 0.2, 0.3, 0.4});
}

TEST_CASE("nice_ticks: min == max is widened around the value", "[svg_plot]") {
    const std::vector<double> five = isbs::nice_ticks(5.0, 5.0, 6);
    REQUIRE(five.size() >= 4);
    CHECK(five.size() <= 8);
    CHECK(five.front() < 5.0);
    CHECK(five.back() > 5.0);
    CHECK(std::count(five.begin(), five.end(), 5.0) == 1);
    CHECK(isbs::nice_ticks(0.0, 0.0, 6) == std::vector<double>{-1, -0.5, 0, 0.5, 1});
    CHECK(isbs::nice_ticks(kNaN, 1.0, 6).empty());
    CHECK(isbs::nice_ticks(0.0, kInf, 6).empty());
}

TEST_CASE("nice_ticks: 4 to 8 evenly spaced 1-2-5 ticks covering any range", "[svg_plot]") {
    for (double lo : {-12345.6, -1.0, -0.0042, 0.0, 0.1, 3.0, 987.0, 1e7})
        for (double span : {1e-3, 0.0271, 0.9, 1.0, 7.3, 19.8, 45.0, 99.0, 1293.0, 6.1e5})
            for (int target : {4, 6, 8}) {
                if (span < 1e-8 * std::fabs(lo)) continue;  // below the precision kept: widened
                const double hi = lo + span;
                const std::vector<double> ticks = isbs::nice_ticks(lo, hi, target);
                INFO("lo " << lo << " span " << span << " target " << target);
                REQUIRE(ticks.size() >= 4);
                REQUIRE(ticks.size() <= 8);
                const double step = ticks[1] - ticks[0];
                const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
                CHECK((std::fabs(mantissa - 1) < 1e-6 || std::fabs(mantissa - 2) < 1e-6 ||
                       std::fabs(mantissa - 5) < 1e-6));
                for (std::size_t i = 1; i < ticks.size(); ++i)
                    CHECK(ticks[i] - ticks[i - 1] == Approx(step).epsilon(1e-6));
                CHECK(ticks.front() <= lo + 1e-9 * step);
                CHECK(ticks.front() > lo - step);
                CHECK(ticks.back() >= hi - 1e-9 * step);
                CHECK(ticks.back() < hi + step);
            }
}

TEST_CASE("log_ticks: the decades covering the range", "[svg_plot]") {
    CHECK(isbs::log_ticks(1e-9, 1.0) == std::vector<double>{1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1});
    CHECK(isbs::log_ticks(2e-7, 0.3) == std::vector<double>{1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1});
    CHECK(isbs::log_ticks(0.3, 2e-7) == isbs::log_ticks(2e-7, 0.3));
    CHECK(isbs::log_ticks(10.0, 10.0) == std::vector<double>{1, 10, 100});
    CHECK(isbs::log_ticks(150.0, 4000.0) == std::vector<double>{100, 1000, 10000});
    // More than 10 decades: every 5th here.
    CHECK(isbs::log_ticks(1e-30, 1.0) == std::vector<double>{1e-30, 1e-25, 1e-20, 1e-15, 1e-10, 1e-5, 1});
    CHECK(isbs::log_ticks(0.0, 1.0).empty());
    CHECK(isbs::log_ticks(-1.0, 1.0).empty());
    CHECK(isbs::log_ticks(kNaN, 1.0).empty());
    CHECK(isbs::log_ticks(1.0, kInf).empty());
}

TEST_CASE("tick_label: compact, without trailing zeros", "[svg_plot]") {
    CHECK(isbs::tick_label(0.0) == "0");
    CHECK(isbs::tick_label(-0.0) == "0");
    CHECK(isbs::tick_label(500.0) == "500");
    CHECK(isbs::tick_label(1500.0) == "1500");
    CHECK(isbs::tick_label(0.05) == "0.05");
    CHECK(isbs::tick_label(0.1) == "0.1");
    CHECK(isbs::tick_label(3 * 0.1) == "0.3");
    CHECK(isbs::tick_label(-2.5) == "-2.5");
    CHECK(isbs::tick_label(0.0001) == "0.0001");
    CHECK(isbs::tick_label(123456.5) == "123456.5");
    CHECK(isbs::tick_label(2.5e-5) == "2.5e-5");
    CHECK(isbs::tick_label(1e-6) == "1e-6");
    CHECK(isbs::tick_label(1e6) == "1e6");
    CHECK(isbs::tick_label(-1.5e7) == "-1.5e7");
    CHECK(isbs::tick_label(kNaN).empty());
    CHECK(isbs::tick_label(kInf).empty());
}

TEST_CASE("Plots of every kind are well-formed, self-contained and finite", "[svg_plot]") {
    for (const std::string& svg : all_kinds_of_plot()) check_plot(svg);
}

TEST_CASE("The well-formedness checker catches broken markup", "[svg_plot]") {
    CHECK(xml_error("<svg><g></g></svg>").empty());
    CHECK(xml_error("<svg a=\"1\"><line b=\"2\"/></svg>").empty());
    CHECK_FALSE(xml_error("<svg><g></svg>").empty());
    CHECK_FALSE(xml_error("<svg a=1></svg>").empty());
    CHECK_FALSE(xml_error("<svg a=\"1\" a=\"2\"></svg>").empty());
    CHECK_FALSE(xml_error("<svg>a < b</svg>").empty());
    CHECK_FALSE(xml_error("<svg>a & b</svg>").empty());
    CHECK_FALSE(xml_error("<svg></svg><svg></svg>").empty());
    CHECK_FALSE(xml_error("<svg>").empty());
}

TEST_CASE("Plots are deterministic, and distinct plots have distinct clip ids", "[svg_plot]") {
    const std::vector<std::string> first = all_kinds_of_plot(), second = all_kinds_of_plot();
    CHECK(first == second);
    std::set<std::string> ids;
    for (const std::string& svg : first) ids.insert(attribute_values(svg, "id").at(0));
    CHECK(ids.size() == first.size());
}

TEST_CASE("Texts are escaped for XML", "[svg_plot]") {
    const std::string title = "a<b & \"c\" 'd'";
    const std::string svg = isbs::line_plot(options(title, {"x <m>"}, {"y & z"}),
                                            {{"<script>", {0, 1}, {0, 1}}, {"s2\x01", {0, 1}, {1, 0}}});
    check_plot(svg);
    CHECK(svg.find("aria-label=\"a&lt;b &amp; &quot;c&quot; &#39;d&#39;\"") != std::string::npos);
    CHECK(svg.find(">a&lt;b &amp; &quot;c&quot; &#39;d&#39;</text>") != std::string::npos);
    CHECK(svg.find(">x &lt;m&gt;</text>") != std::string::npos);
    CHECK(svg.find(">y &amp; z</text>") != std::string::npos);
    CHECK(svg.find(">&lt;script&gt;</text>") != std::string::npos);
    CHECK(svg.find(">s2\uFFFD</text>") != std::string::npos);  // a control character XML forbids becomes U+FFFD
    const std::string bars = isbs::bar_chart(options(), {"x&y"}, {{"g", {}, {1}}});
    check_plot(bars);
    CHECK(bars.find(">x&amp;y</text>") != std::string::npos);
}

TEST_CASE("Non-finite points break a line", "[svg_plot]") {
    const std::string svg = isbs::line_plot(options(), {{"s", {0, 1, 2, 3, 4, 5, 6}, {1, 2, kNaN, 4, 5, kInf, 3}}});
    check_plot(svg);
    const auto lines = polylines(svg);
    REQUIRE(lines.size() == 2);
    CHECK(lines[0].size() == 2);
    CHECK(lines[1].size() == 2);
    CHECK(count(svg, "<circle") == 1);  // the isolated last point
    const std::string nan_x = isbs::line_plot(options(), {{"s", {0, kNaN, 2, 3}, {1, 2, 3, 4}}});
    check_plot(nan_x);
    CHECK(polylines(nan_x).size() == 1);
    CHECK(count(nan_x, "<circle") == 1);
}

TEST_CASE("Points <= 0 are skipped on a log axis", "[svg_plot]") {
    const std::string svg =
        isbs::line_plot(options("log", {"x"}, {"y", true}), {{"s", {0, 1, 2, 3, 4, 5}, {1, 0.1, 0, 0.01, -1, 0.001}}});
    check_plot(svg);
    CHECK(polylines(svg).size() == 1);
    CHECK(count(svg, "<circle") == 2);
    CHECK(svg.find(">1e-3</text>") != std::string::npos);  // the axis reaches the smallest usable value
    CHECK(svg.find(">1</text>") != std::string::npos);
    const std::string log_x =
        isbs::line_plot(options("log x", {"x", true}), {{"s", {-1, 0, 1, 10, 100}, {1, 2, 3, 4, 5}}});
    check_plot(log_x);
    REQUIRE(polylines(log_x).size() == 1);
    CHECK(polylines(log_x)[0].size() == 3);
}

TEST_CASE("Step lines hold each level until the next x, also into a skipped point", "[svg_plot]") {
    const std::string svg =
        isbs::line_plot(options("exceedance", {"d"}, {"P", true}), {{"P", {1, 2, 3}, {1, 0.5, 0}}}, {}, true);
    check_plot(svg);
    const auto lines = polylines(svg);
    REQUIRE(lines.size() == 1);
    const auto& p = lines[0];
    REQUIRE(p.size() == 4);  // (1, 1) (2, 1) (2, 0.5) (3, 0.5)
    CHECK(p[1].second == p[0].second);
    CHECK(p[2].first == p[1].first);
    CHECK(p[3].second == p[2].second);
    CHECK(p[3].first > p[2].first);
    const std::string linear = isbs::line_plot(options(), {{"s", {0, 1, 2}, {3, 2, 1}}}, {}, true);
    REQUIRE(polylines(linear).size() == 1);
    CHECK(polylines(linear)[0].size() == 5);
}

TEST_CASE("Data outside fixed bounds is clipped, and coordinates stay near the plot", "[svg_plot]") {
    Series wild{"wild", {}, {}};
    for (int i = -50; i <= 50; ++i) {
        wild.x.push_back(i);
        wild.y.push_back(i % 2 == 0 ? 1e300 : -1e300);
    }
    wild.x.push_back(1e308);
    wild.y.push_back(0.5);
    const Band band{{-100, 0, 5, 100}, {-1e300, 0.2, 0.3, -5}, {1e300, 0.8, 0.7, 5}, "band"};
    const std::string svg =
        isbs::line_plot(options("clipped", {"x", false, 0.0, 10.0}, {"y", false, 0.0, 1.0}), {wild}, {band});
    check_plot(svg);
    CHECK(svg.find("<g clip-path=\"url(#") != std::string::npos);
    CHECK(svg.size() < 20000);
    const ClipRect clip = clip_rect(svg);
    const double slack = 6.01;  // geometry is cut 8 px outside the plot area, the clipPath 2 px
    std::size_t points = 0;
    for (const std::string& value : attribute_values(svg, "points"))
        for (const auto& [x, y] : parse_points(value)) {
            ++points;
            CHECK(x >= clip.left - slack);
            CHECK(x <= clip.right + slack);
            CHECK(y >= clip.top - slack);
            CHECK(y <= clip.bottom + slack);
        }
    CHECK(points > 0);
    CHECK(svg.find(">10</text>") != std::string::npos);
    CHECK(svg.find(">12</text>") == std::string::npos);
}

TEST_CASE("Bars stop at the edges of the plot area", "[svg_plot]") {
    const auto check_bars_inside = [](const std::string& svg, const char* fill, std::size_t bars) {
        check_plot(svg);
        const ClipRect clip = clip_rect(svg);  // the plot area grown by 2 px
        std::size_t seen = 0;
        for (std::size_t at = svg.find("<rect", svg.find("</clipPath>")); at != std::string::npos;
             at = svg.find("<rect", at + 1)) {
            const std::string rect = svg.substr(at, svg.find("/>", at) - at);
            if (attribute_values(rect, "fill").at(0) != fill || !attribute_values(rect, "fill-opacity").empty())
                continue;
            const double y = std::stod(attribute_values(rect, "y").at(0));
            if (y < clip.top) continue;  // a legend swatch
            ++seen;
            CHECK(y >= clip.top + 2.0 - 0.01);
            CHECK(y + std::stod(attribute_values(rect, "height").at(0)) <= clip.bottom - 2.0 + 0.01);
        }
        CHECK(seen == bars);
    };
    // Log bars reach down to the axis, not past it; counts above a fixed maximum stop at the top.
    check_bars_inside(isbs::bar_chart(options("log", {"c"}, {"p", true}), {"a", "b"}, {{"g", {}, {2e-6, 1e-2}}}),
                      "#0072B2", 2);
    check_bars_inside(isbs::histogram(options("h", {"x"}, {"n", false, 0.0, 2.0}), {1, 1, 1, 1, 2}, 2), "#0072B2", 2);
}

TEST_CASE("A band reaches the bottom where its low is 0 on a log axis", "[svg_plot]") {
    const Band band{{1, 2, 3}, {0.1, 0.0, 0.001}, {1, 0.5, 0.01}, ""};
    const std::string svg =
        isbs::line_plot(options("band", {"x"}, {"P", true}), {{"P", {1, 2, 3}, {0.5, 0.2, 0.005}}}, {band}, true);
    check_plot(svg);
    REQUIRE(count(svg, "<polygon") == 1);
    double lowest = 0.0;
    for (const auto& point : parse_points(attribute_values(svg.substr(svg.find("<polygon")), "points").at(0)))
        lowest = std::max(lowest, point.second);
    CHECK(lowest > clip_rect(svg).bottom);
    CHECK(svg.find(">1e-3</text>") != std::string::npos);  // a low of 0 does not stretch the axis
    CHECK(svg.find(">1e-4</text>") == std::string::npos);
}

TEST_CASE("Collinear points along a horizontal run collapse", "[svg_plot]") {
    Series flat{"flat", {}, {}};
    for (int i = 0; i <= 10000; ++i) {
        flat.x.push_back(i);
        flat.y.push_back(1.0);
    }
    const std::string svg = isbs::line_plot(options(), {flat});
    check_plot(svg);
    REQUIRE(polylines(svg).size() == 1);
    CHECK(polylines(svg)[0].size() == 2);
}

TEST_CASE("Empty data gives axes and a centred 'no data'", "[svg_plot]") {
    const std::vector<std::string> plots = {
        isbs::line_plot(options(), {}),
        isbs::line_plot(options(), {{"s", {kNaN, 1}, {1, kInf}}}),
        isbs::line_plot(options("log", {"x", true}, {"y", true}), {{"s", {0, -1}, {1, 2}}}),
        isbs::histogram(options(), {}, 20),
        isbs::histogram(options(), {kNaN, kInf}, 20),
        isbs::histogram(options(), {}, 20, 100.0, "limit"),
        isbs::bar_chart(options(), {}, {}),
        isbs::bar_chart(options(), {"a", "b"}, {}),
        isbs::bar_chart(options(), {"a"}, {{"g", {}, {kNaN}}}),
    };
    for (const std::string& svg : plots) {
        check_plot(svg);
        CHECK(count(svg, ">no data</text>") == 1);
        CHECK(count(svg, "<line") >= 2);  // the axes
    }
    CHECK(count(isbs::line_plot(options(), {{"s", {1}, {1}}}), "no data") == 0);
}

TEST_CASE("Odd sizes and bin counts do not break a plot", "[svg_plot]") {
    PlotOptions tiny = options("a title far too long to fit into the narrowest canvas that a plot can have");
    tiny.width_px = 10;
    tiny.height_px = kNaN;
    const std::string svg = isbs::histogram(tiny, {1, 2, 3}, -5);
    check_plot(svg);
    CHECK(svg.find("viewBox=\"0 0 240 360\"") != std::string::npos);
    CHECK(svg.find("&#8230;") != std::string::npos);
    check_plot(isbs::histogram(options(), {1, 2, 3}, 1000000));
    check_plot(isbs::histogram(options(), {1200, 1200, 1200}, 10));
}

TEST_CASE("Histogram: counted bins with integer count ticks", "[svg_plot]") {
    std::vector<double> values;
    for (int i = 0; i < 10; ++i) values.push_back(i + 0.5);
    values.push_back(20.0);  // outside the fixed bounds: not counted
    values.push_back(-5.0);
    values.push_back(kNaN);  // skipped
    const std::string svg = isbs::histogram(options("h", {"x", false, 0.0, 10.0}, {}), values, 10);
    check_plot(svg);
    CHECK(count(svg, "fill=\"#0072B2\"") == 10);
    std::set<std::string> heights;
    for (std::size_t at = svg.find("fill=\"#0072B2\""); at != std::string::npos;
         at = svg.find("fill=\"#0072B2\"", at + 1)) {
        const std::size_t start = svg.rfind("<rect", at);
        heights.insert(attribute_values(svg.substr(start, at - start), "height").at(0));
    }
    CHECK(heights.size() == 1);
    CHECK(svg.find(">count</text>") != std::string::npos);  // the default y title

    const std::string few = isbs::histogram(options(), {1, 2, 2}, 2);
    check_plot(few);
    CHECK(few.find(">0.5</text>") == std::string::npos);
    CHECK(few.find(">2</text>") != std::string::npos);
}

TEST_CASE("Histogram: the marker is drawn, labelled and kept in view", "[svg_plot]") {
    const std::string svg = isbs::histogram(options(), {10, 20, 30, 40, 50}, 5, 2500.0, "runway end");
    check_plot(svg);
    CHECK(count(svg, "stroke-dasharray") == 1);
    CHECK(svg.find(">runway end</text>") != std::string::npos);
    CHECK(svg.find(">2500</text>") != std::string::npos);
    const std::string hidden = isbs::histogram(options("h", {"x", false, 0.0, 100.0}), {10, 20}, 5, 2500.0, "end");
    check_plot(hidden);
    CHECK(count(hidden, "stroke-dasharray") == 0);
    CHECK(hidden.find(">end</text>") == std::string::npos);
    CHECK(count(isbs::histogram(options(), {1, 2}, 5, kNaN, "x"), "stroke-dasharray") == 0);
}

TEST_CASE("Bar chart: one bar per group and category, gaps for missing values", "[svg_plot]") {
    const std::string svg = isbs::bar_chart(options(), {"a", "b", "c"}, {{"g1", {}, {1, 2, 3}}, {"g2", {}, {1, kNaN}}});
    check_plot(svg);
    CHECK(count(svg, "fill=\"#0072B2\"") == 3 + 1);  // bars and the legend swatch
    CHECK(count(svg, "fill=\"#D55E00\"") == 1 + 1);
    CHECK(svg.find(">g1</text>") != std::string::npos);
    CHECK(svg.find(">0</text>") != std::string::npos);  // an automatic linear axis includes zero

    const std::string single = isbs::bar_chart(options(), {"a"}, {{"only", {}, {2}}});
    CHECK(single.find(">only</text>") == std::string::npos);  // no legend for one group
}

TEST_CASE("Bar chart: long category names are shortened, the full name kept as a tooltip", "[svg_plot]") {
    const std::string name = "a_configuration_name_much_too_long_for_its_slot_in_the_chart";
    const std::string svg = isbs::bar_chart(options(), {name, "b", "c", "d", "e"}, {{"g", {}, {1, 2, 3, 4, 5}}});
    check_plot(svg);
    CHECK(svg.find("<title>" + name + "</title>") != std::string::npos);
    CHECK(svg.find("&#8230;</text>") != std::string::npos);
    CHECK(svg.find(">b</text>") != std::string::npos);
}

TEST_CASE("Line plot: a legend only with more than one entry", "[svg_plot]") {
    const Series a{"alpha", {0, 1}, {0, 1}}, b{"", {0, 1}, {1, 0}};
    CHECK(isbs::line_plot(options(), {a}).find(">alpha</text>") == std::string::npos);
    const std::string two = isbs::line_plot(options(), {a, b});
    CHECK(two.find(">alpha</text>") != std::string::npos);
    CHECK(two.find(">series 2</text>") != std::string::npos);
    const std::string with_band = isbs::line_plot(options(), {a}, {{{0, 1}, {0, 0.5}, {0.5, 1}, "95 % band"}});
    CHECK(with_band.find(">alpha</text>") != std::string::npos);
    CHECK(with_band.find(">95 % band</text>") != std::string::npos);
}

TEST_CASE("Axes: log decades labelled, minor ticks unlabelled, fixed linear bounds kept", "[svg_plot]") {
    const std::string svg = isbs::line_plot(options("log", {"d"}, {"P", true}), {{"P", {0, 1, 2}, {1, 1e-3, 2e-6}}});
    check_plot(svg);
    for (const char* label : {">1e-6<", ">1e-5<", ">1e-4<", ">1e-3<", ">1e-2<", ">1e-1<", ">1<"})
        CHECK(svg.find(label) != std::string::npos);
    // 6 decades with 8 minor ticks each, plus the x axis's majors: more tick lines than labels.
    CHECK(count(svg, "<line") > 7 + 6 * 8);
    const std::string fixed =
        isbs::line_plot(options("slip", {"t"}, {"slip", false, -0.05, 1.0}), {{"slip", {0, 1, 2}, {0.1, 0.2, 0.15}}});
    for (const char* label : {">0<", ">0.2<", ">0.4<", ">0.6<", ">0.8<", ">1<"})
        CHECK(fixed.find(label) != std::string::npos);
    CHECK(fixed.find(">-0.2<") == std::string::npos);
}
