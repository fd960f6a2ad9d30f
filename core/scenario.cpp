#include "scenario.h"

#include <charconv>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "builtin_scenarios.h"
#include "toml_input.h"
#include "input_error.h"
#include "parameter_table.h"

namespace isbs {
namespace {

/// Sets every numeric leaf under `table` as the parameter named by its dotted path.
void apply_table(const toml::table& table, const std::string& prefix, Parameters& p, const std::string& source) {
    for (const auto& [key, node] : table) {
        const std::string path = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
        if (const toml::table* inner = node.as_table()) {
            apply_table(*inner, path, p, source);
            continue;
        }
        require_parameter(path, toml_location(source, key, path));  // an unknown key is reported at the key
        const InputLocation where = toml_location(source, node, path);
        if (const auto value = node.value<double>(); value && (node.is_floating_point() || node.is_integer()))
            set_parameter(p, path, *value, where);
        else
            throw InputError(where, "expected a number");
    }
}

std::string builtin_list() {
    std::string list;
    for (const auto& name : builtin_scenario_names()) list += (list.empty() ? "" : ", ") + name;
    return list;
}

}  // namespace

std::string read_input_file(const std::string& path) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) throw InputError({path, 0, ""}, "no such file");
    if (std::filesystem::is_directory(path, error)) throw InputError({path, 0, ""}, "a folder, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError({path, 0, ""}, std::string("cannot read the file: ") + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str().empty()) throw InputError({path, 0, ""}, "the file is empty");
    return text.str();
}

std::vector<std::string> builtin_scenario_names() {
    std::vector<std::string> names;
    for (const auto& builtin : builtin_scenarios()) names.emplace_back(builtin.name);
    return names;
}

Scenario parse_scenario(std::string_view toml_text, const std::string& source) {
    const toml::table root = parse_toml(toml_text, source);
    Scenario scenario;
    scenario.source = source;
    scenario.parameters = default_parameters();
    toml::table parameters;
    for (const auto& [key, node] : root) {
        const InputLocation where = toml_location(source, node, std::string(key.str()));
        if (key.str() == "name" || key.str() == "description") {
            const auto text = node.value<std::string>();
            if (!text) throw InputError(where, "expected a string");
            (key.str() == "name" ? scenario.name : scenario.description) = *text;
        } else if (node.is_table()) {
            apply_table(*node.as_table(), std::string(key.str()), scenario.parameters, source);
        } else {
            require_parameter(key.str(), toml_location(source, key, std::string(key.str())));
            throw InputError(where, "expected a table of parameters, e.g. [aircraft] mass = 6000.0");
        }
    }
    if (scenario.name.empty()) throw InputError({source, 1, "name"}, "a scenario needs a name");
    return scenario;
}

Scenario load_scenario(const std::string& name_or_file) {
    for (const auto& builtin : builtin_scenarios()) {
        if (builtin.name == name_or_file) {
            Scenario scenario = parse_scenario(builtin.toml, std::string(builtin.name) + ".toml (built-in)");
            scenario.source = "built-in";
            return scenario;
        }
    }
    if (!std::filesystem::exists(name_or_file))
        throw InputError({"", 0, "--scenario"}, "unknown scenario '" + name_or_file + "': not a built-in (" +
                                                    builtin_list() + ") and no such file");
    return parse_scenario(read_input_file(name_or_file), name_or_file);
}

Scenario load_scenario(const std::string& name_or_file, std::span<const std::string> overrides) {
    Scenario loaded = load_scenario(name_or_file);
    for (const auto& assignment : overrides) apply_override(loaded.parameters, assignment);
    return loaded;
}

double parse_number(std::string_view text, const InputLocation& where) {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value))
        throw InputError(where, "'" + std::string(text) + "' is not a number");
    return value;
}

void apply_override(Parameters& p, std::string_view assignment) {
    const auto equals = assignment.find('=');
    if (equals == std::string_view::npos)
        throw InputError({"", 0, "--set"}, "expected key=value, got '" + std::string(assignment) + "'");
    std::string_view key = assignment.substr(0, equals);
    while (!key.empty() && key.back() == ' ') key.remove_suffix(1);
    const InputLocation where{"", 0, std::string(key)};
    require_parameter(key, where);
    set_parameter(p, key, parse_number(assignment.substr(equals + 1), where), where);
}

}  // namespace isbs
