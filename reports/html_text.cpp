#include "html_text.h"

#include <cmath>

#include "text.h"

namespace isbs {

std::string html_number(double value, int significant) {
    if (std::isnan(value)) return "–";
    if (std::isinf(value)) return value > 0 ? "∞" : "−∞";
    return significant_text(value, significant);
}

std::string html_interval(double value, const Interval& ci) {
    return html_number(value) + " <span class=dim>[" + html_number(ci.low) + ", " + html_number(ci.high) + "]</span>";
}

std::string html_interval(const ProbabilityEstimate& e) { return html_interval(e.probability, {e.ci_low, e.ci_high}); }

}  // namespace isbs
