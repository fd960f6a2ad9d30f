#pragma once
// The one parameter table (docs/parameters.md): key, unit, default, allowed range and a
// one-line doc for every parameter. It drives defaults, validation, `--set`
// overrides, scenario files, campaign inputs, `isbs params` and the docs.

#include <span>
#include <string>
#include <string_view>

#include "input_error.h"
#include "parameters.h"

namespace isbs {

/// What values a parameter takes: any real number in its range, or a count (a whole
/// number: 2.5 is refused). No parameter is a signed integer.
enum class ParameterKind { real, count };

struct ParameterInfo {
    std::string_view key;
    std::string_view unit;        ///< "-" for dimensionless
    double default_value;
    double min_value;             ///< allowed range, inclusive
    double max_value;
    std::string_view doc;
    double& (*field)(Parameters&);
    ParameterKind kind = ParameterKind::real;

    double get(const Parameters& p) const { return field(const_cast<Parameters&>(p)); }
};

/// Every parameter, in the order `isbs params` shows them.
std::span<const ParameterInfo> parameter_table();

/// The table entry for `key`, or nullptr.
const ParameterInfo* find_parameter(std::string_view key);

/// The table entry for `key`; an InputError naming the nearest key otherwise.
const ParameterInfo& require_parameter(std::string_view key, const InputLocation& where);

/// The known key closest to `key` by edit distance.
std::string nearest_parameter_key(std::string_view key);

/// All parameters at their defaults (scenario `paper-sim`).
Parameters default_parameters();

/// Sets one parameter after checking it against its allowed range.
void set_parameter(Parameters& p, std::string_view key, double value, const InputLocation& where);

/// "value out of range" text for a table entry: names the range and the unit.
std::string range_text(const ParameterInfo& info);

}  // namespace isbs
