#include "campaign_toml.h"

#include <algorithm>
#include <cmath>
#include <vector>
#include <limits>
#include <variant>

#include "toml_input.h"

namespace isbs::campaign_toml {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string list(std::initializer_list<std::string_view> names) {
    std::string text;
    for (const auto name : names) text += (text.empty() ? "" : ", ") + std::string(name);
    return text;
}

}  // namespace

InputLocation at(const Context& context, const toml::node& node, const std::string& key) {
    return toml_location(context.file, node, key);
}

InputLocation at(const Context& context, const toml::key& key, const std::string& name) {
    return toml_location(context.file, key, name);
}

double number(const Context& context, const toml::node& node, const std::string& key) {
    if (node.is_integer()) return static_cast<double>(node.as_integer()->get());
    if (node.is_floating_point()) {
        const double value = node.as_floating_point()->get();
        if (std::isfinite(value)) return value;
        throw InputError(at(context, node, key), "expected a finite number");
    }
    throw InputError(at(context, node, key), "expected a number");
}

long long integer(const Context& context, const toml::node& node, const std::string& key, long long min,
                  long long max) {
    if (!node.is_integer()) throw InputError(at(context, node, key), "expected an integer");
    const long long value = node.as_integer()->get();
    if (value < min || value > max)
        throw InputError(at(context, node, key), "value " + std::to_string(value) + " out of range: allowed range [" +
                                                     std::to_string(min) + ", " + std::to_string(max) + "]");
    return value;
}

std::string text(const Context& context, const toml::node& node, const std::string& key) {
    if (const auto* s = node.as_string()) return s->get();
    throw InputError(at(context, node, key), "expected a string");
}

void check_keys(const Context& context, const toml::table& table, const std::string& prefix,
                std::initializer_list<std::string_view> allowed) {
    for (const auto& [key, node] : table) {
        bool known = false;
        for (const auto a : allowed) known = known || key.str() == a;
        if (known) continue;
        const std::string full = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
        throw InputError(at(context, key, full), "unknown key (allowed: " + list(allowed) + ")");
    }
}

namespace {

/// The smallest interval holding every value of each kind of distribution.
struct Support {
    using Interval = std::pair<double, double>;
    Interval operator()(const FixedDistribution& d) const { return {d.value, d.value}; }
    Interval operator()(const UniformDistribution& d) const { return {d.min, d.max}; }
    Interval operator()(const LogUniformDistribution& d) const { return {d.min, d.max}; }
    Interval operator()(const NormalDistribution& d) const {
        return {d.truncation.lower.value_or(-kInfinity), d.truncation.upper.value_or(kInfinity)};
    }
    Interval operator()(const LogNormalDistribution& d) const {
        return {std::max(0.0, d.truncation.lower.value_or(0.0)), d.truncation.upper.value_or(kInfinity)};
    }
    Interval operator()(const CategoricalDistribution& /*d*/) const { return {0.0, 0.0}; }
};

}  // namespace

std::pair<double, double> distribution_support(const Distribution& d) { return std::visit(Support{}, d); }

Distribution distribution(const Context& context, const toml::node& node, const std::string& key) {
    if (node.is_number()) return FixedDistribution{number(context, node, key)};
    const toml::table* table = node.as_table();
    if (!table)
        throw InputError(at(context, node, key),
                         "expected a number or a distribution such as { uniform = { min = 1, max = 2 } }");
    const std::initializer_list<std::string_view> kinds = {"fixed",     "uniform",    "normal",
                                                                      "lognormal", "loguniform", "categorical"};
    const toml::node* body = nullptr;
    std::string kind;
    for (const auto& [name, value] : *table) {
        if (name.str() == "min" || name.str() == "max") continue;
        bool known = false;
        for (const auto k : kinds) known = known || name.str() == k;
        if (!known || body)
            throw InputError(at(context, value, key + "." + std::string(name.str())),
                             known ? "a distribution has exactly one kind"
                                   : "unknown distribution (distributions: " + list(kinds) + ")");
        body = &value;
        kind = std::string(name.str());
    }
    if (!body) throw InputError(at(context, node, key), "no distribution given (distributions: " + list(kinds) + ")");
    const std::string body_key = key + "." + kind;
    const bool truncatable = kind == "normal" || kind == "lognormal";
    for (const char* bound : {"min", "max"})
        if (const toml::node* b = table->get(bound); b && !truncatable)
            throw InputError(at(context, *b, key + "." + bound),
                             "min/max beside the distribution truncate normal and lognormal only; for " + kind +
                                 " put them inside it");

    Distribution d;
    const auto field = [&](const toml::table& t, const char* name) {
        const toml::node* n = t.get(name);
        if (!n) throw InputError(at(context, *body, body_key + "." + name), "missing (required)");
        return number(context, *n, body_key + "." + name);
    };
    const auto truncation = [&] {
        Truncation bounds;
        if (const toml::node* b = table->get("min")) bounds.lower = number(context, *b, key + ".min");
        if (const toml::node* b = table->get("max")) bounds.upper = number(context, *b, key + ".max");
        return bounds;
    };
    if (kind == "fixed") {
        d = FixedDistribution{number(context, *body, body_key)};
    } else if (kind == "categorical") {
        const toml::table* t = body->as_table();
        if (!t) throw InputError(at(context, *body, body_key), "expected a table of name = weight");
        std::vector<std::string> names;
        std::vector<double> weights;
        for (const auto& [name, weight] : *t) {
            names.emplace_back(name.str());
            weights.push_back(number(context, weight, body_key + "." + std::string(name.str())));
        }
        d = CategoricalDistribution{.names = std::move(names), .weights = std::move(weights)};
    } else {
        const toml::table* t = body->as_table();
        if (!t) throw InputError(at(context, *body, body_key), "expected a table of the distribution's parameters");
        if (kind == "uniform" || kind == "loguniform") {
            check_keys(context, *t, body_key, {"min", "max"});
            const double min = field(*t, "min");
            const double max = field(*t, "max");
            if (kind == "uniform") {
                d = UniformDistribution{.min = min, .max = max};
            } else {
                d = LogUniformDistribution{.min = min, .max = max};
            }
        } else if (kind == "normal") {
            check_keys(context, *t, body_key, {"mean", "sd"});
            d = NormalDistribution{.mean = field(*t, "mean"), .sd = field(*t, "sd"), .truncation = truncation()};
        } else {
            check_keys(context, *t, body_key, {"mu", "sigma"});
            d = LogNormalDistribution{.mu = field(*t, "mu"), .sigma = field(*t, "sigma"), .truncation = truncation()};
        }
    }
    if (const auto problem = distribution_problem(d)) throw InputError(at(context, node, key), *problem);
    return d;
}

}  // namespace isbs::campaign_toml
