#pragma once
// How the HTML report prints numbers and intervals, in every section alike (and
// golden-file stable: fixed significant digits).

#include <string>

#include "campaign_rows.h"
#include "intervals.h"

namespace isbs {

/// `value` to `significant` digits; "–" for NaN, "∞" / "−∞" for infinities.
std::string html_number(double value, int significant = 4);

/// "p [low, high]", the interval dimmed.
std::string html_interval(const ProbabilityEstimate& e);
std::string html_interval(double value, const Interval& ci);

}  // namespace isbs
