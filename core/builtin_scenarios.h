#pragma once
// The scenario files shipped in scenarios/, compiled into the library.

#include <span>
#include <string_view>

namespace isbs {

struct BuiltinScenario {
    std::string_view name;
    std::string_view toml;  ///< the file's text
};

std::span<const BuiltinScenario> builtin_scenarios();

}  // namespace isbs
