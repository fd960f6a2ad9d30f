#pragma once
// Helpers for reading TOML nodes into campaign values with file:line:column: key errors.

#include <string>

#include <toml++/toml.h>

#include "distribution.h"
#include "input_error.h"

namespace isbs::campaign_toml {

struct Context {
    std::string file;
};

/// Where a value stands (file, line, column), read as `key`.
InputLocation at(const Context& context, const toml::node& node, const std::string& key);
/// Where a key stands: for errors about the key itself (unknown, not allowed here).
InputLocation at(const Context& context, const toml::key& key, const std::string& name);

/// The node as a number (integer or float), else "expected a number".
double number(const Context& context, const toml::node& node, const std::string& key);
/// The node as an integer within [min, max].
long long integer(const Context& context, const toml::node& node, const std::string& key, long long min, long long max);
/// The node as a string.
std::string text(const Context& context, const toml::node& node, const std::string& key);

/// A number (a fixed value) or an inline table holding one distribution:
/// { normal = { mean, sd }, min?, max? }, { uniform = { min, max } },
/// { lognormal = { mu, sigma }, min?, max? }, { loguniform = { min, max } },
/// { categorical = { name = weight, ... } }, { fixed = value }.
Distribution distribution(const Context& context, const toml::node& node, const std::string& key);

/// The smallest interval holding every value the distribution can take (±inf when unbounded).
std::pair<double, double> distribution_support(const Distribution& distribution);

/// The node, a string, as one of `names`' values; else "unknown <what> '<text>'
/// (<what_plural>: a, b, …)".
template <class Value>
Value choice(const Context& context, const toml::node& node, const std::string& key, std::string_view what,
             std::string_view what_plural, std::initializer_list<std::pair<std::string_view, Value>> names) {
    const std::string given = text(context, node, key);
    std::string list;
    for (const auto& [name, value] : names) {
        if (name == given) return value;
        list += (list.empty() ? "" : ", ") + std::string(name);
    }
    throw InputError(at(context, node, key), "unknown " + std::string(what) + (what.empty() ? "'" : " '") + given +
                                                 "' (" + std::string(what_plural) + ": " + list + ")");
}

/// Rejects keys of `table` not in `allowed` ("unknown key ... (allowed: ...)").
void check_keys(const Context& context, const toml::table& table, const std::string& prefix,
                std::initializer_list<std::string_view> allowed);

}  // namespace isbs::campaign_toml
