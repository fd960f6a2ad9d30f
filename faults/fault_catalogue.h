#pragma once
// The fault catalogue (FAULTS.md §1) as typed data: every fault the plant can
// suffer, with its severity parameters (unit, default, allowed range) and doc.

#include <optional>
#include <span>
#include <string_view>

#include "configurations.h"

namespace isbs {

enum class FaultKind {
    pump_shaft_shear,
    pump_wear,
    servo_leakage,
    accumulator_precharge_loss,
    relief_stuck_open,
    shutoff_stuck_closed,
    wheel_speed_sensor,
    ground_speed_sensor,
    central_hydraulic_loss,
    backup_motor_fail,
};

/// A numeric severity parameter of a fault.
struct SeverityInfo {
    std::string_view key;
    std::string_view unit;
    double default_value;
    double min_value;   ///< allowed range, inclusive
    double max_value;
    std::string_view doc;
};

/// How a faulty sensor reads (FAULTS.md §1): reading + value, reading · (1 + value),
/// the last reading before the onset, or 0.
enum class SensorMode { bias, scale, stuck, dropout };

/// A sensor-fault mode; `value_unit` empty when the mode takes no value.
struct SensorModeInfo {
    SensorMode mode;
    std::string_view name;
    std::string_view value_unit;
    double min_value;
    double max_value;
    std::string_view doc;
};

struct FaultInfo {
    FaultKind kind;
    std::string_view id;
    std::string_view doc;
    bool latent;                                 ///< present from touchdown; takes no onset
    std::span<const SeverityInfo> severities;
    std::span<const SensorModeInfo> modes;       ///< sensor faults only
    /// The configuration whose backup component it breaks; nullopt: an ISBS component, present everywhere.
    std::optional<Configuration> component_of = std::nullopt;
};

std::span<const FaultInfo> fault_catalogue();
const FaultInfo& fault_info(FaultKind kind);
const FaultInfo* find_fault(std::string_view id);

/// False when the fault breaks a component the configuration does not have: it is
/// inert there, and a landing with it is its own fault-free twin (STATISTICS.md).
bool fault_acts_in(FaultKind kind, Configuration configuration);

/// The ids, comma-separated, for error messages.
std::string_view fault_id_list();

}  // namespace isbs
