#pragma once
// Redundancy configurations (docs/faults.md, "Redundancy configurations"; paper Figs. 2–5): which backup source
// backs the ISBS pump up, and from when.

#include <span>
#include <string>
#include <string_view>

namespace isbs {

enum class Configuration { isbs, aux_motor, backup_motor, central };

struct ConfigurationInfo {
    Configuration kind;
    std::string_view id;
    std::string_view figure;         ///< the paper's figure
    std::string_view doc;
    std::string_view parameter_prefix;  ///< its parameters in the table ("" for none)
};

std::span<const ConfigurationInfo> configurations();
const ConfigurationInfo& configuration_info(Configuration kind);

/// The configuration called `id`; InputError (key `key`) listing the valid ids otherwise.
Configuration require_configuration(std::string_view id, const std::string& key);

/// The ids, comma-separated.
std::string configuration_list();

}  // namespace isbs
