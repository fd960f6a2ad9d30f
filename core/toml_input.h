#pragma once
// Reading TOML input with its place: the one parse of every isbs TOML file (scenario
// and campaign files), and the file:line:column of any node for error messages.

#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "input_error.h"

namespace isbs {

/// Parses `text`, read from `source`, after the nesting-depth guard (toml_depth.h); a
/// syntax error is an InputError "SOURCE:LINE:COLUMN: TOML syntax error: …".
toml::table parse_toml(std::string_view text, const std::string& source);

/// Where a value stands in `file` (the line and column of its first character), read as `key`.
InputLocation toml_location(const std::string& file, const toml::node& value, std::string key);
/// Where a key stands (for errors about the key itself, such as an unknown one).
InputLocation toml_location(const std::string& file, const toml::key& key, std::string name);

}  // namespace isbs
