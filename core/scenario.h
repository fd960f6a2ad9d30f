#pragma once
// Scenarios: a named parameter set. A scenario file (TOML) holds `name`,
// `description` and tables of parameter keys, e.g. `[aircraft] mass = 6000.0`;
// every key not set keeps its default from the parameter table.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "parameters.h"

namespace isbs {

struct Scenario {
    std::string name;
    std::string description;
    std::string source;       ///< "built-in" or the file path
    Parameters parameters;
};

/// Names of the scenarios compiled into isbs.
std::vector<std::string> builtin_scenario_names();

/// A built-in scenario by name, else a scenario file by path. InputError when neither.
Scenario load_scenario(const std::string& name_or_file);

/// The scenario with `--set` overrides ("key=value") applied in order: they change
/// the nominal model too.
Scenario load_scenario(const std::string& name_or_file, std::span<const std::string> overrides);

/// Parses scenario TOML; `source` names it in error messages.
Scenario parse_scenario(std::string_view toml_text, const std::string& source);

/// Applies "key=value" (a `--set` override) to `p`.
void apply_override(Parameters& p, std::string_view assignment);

/// The bytes of a user's input file; InputError "cannot read the file" naming it otherwise.
std::string read_input_file(const std::string& path);

/// Parses a whole string as a finite number; InputError "not a number" otherwise.
double parse_number(std::string_view text, const struct InputLocation& where);

}  // namespace isbs
