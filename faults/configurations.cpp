#include "configurations.h"

#include <array>

#include "enum_table.h"
#include "input_error.h"

namespace isbs {
namespace {

constexpr std::array kConfigurations = {
    ConfigurationInfo{Configuration::isbs, "isbs", "Fig. 2", "the ISBS alone: no backup source", ""},
    ConfigurationInfo{Configuration::aux_motor, "isbs+aux-motor", "Fig. 3",
                      "a small electric motor drives a pump while braking below aux_motor.v_on (no monitor needed)",
                      "aux_motor."},
    ConfigurationInfo{Configuration::backup_motor, "isbs+backup-motor", "Fig. 5",
                      "a backup motor starts backup_motor.t_engage after the supply monitor trips", "backup_motor."},
    ConfigurationInfo{Configuration::central, "isbs+central", "Fig. 4",
                      "a selector valve connects the central hydraulic source central.t_switch after the monitor trips",
                      "central."},
};

static_assert(indexed_by_kind(kConfigurations), "kConfigurations[i] must describe Configuration i (configuration_info indexes it)");
static_assert(kConfigurations.size() == static_cast<std::size_t>(Configuration::central) + 1, "a configuration lacks its entry");

}  // namespace

std::span<const ConfigurationInfo> configurations() { return kConfigurations; }

const ConfigurationInfo& configuration_info(Configuration kind) {
    return kConfigurations[static_cast<std::size_t>(kind)];
}

std::string configuration_list() {
    std::string list;
    for (const auto& info : kConfigurations) list += (list.empty() ? "" : ", ") + std::string(info.id);
    return list;
}

Configuration require_configuration(std::string_view id, const std::string& key) {
    for (const auto& info : kConfigurations)
        if (info.id == id) return info.kind;
    throw InputError({"", 0, key}, "unknown configuration '" + std::string(id) + "' (configurations: " +
                                       configuration_list() + ")");
}

}  // namespace isbs
