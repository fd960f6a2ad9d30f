#pragma once
// The fault catalogue (docs/faults.md, "The fault catalogue") as typed data: every fault the plant can
// suffer, with its severity parameters (unit, default, allowed range), its doc and
// its effect on a landing. A fault is one row here: the injector (fault_injector.h)
// and the run (run.h) apply the rows' effects and name no fault themselves.

#include <optional>
#include <span>
#include <string_view>

#include "configurations.h"
#include "landing_hooks.h"
#include "parameters.h"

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

/// How a faulty sensor reads (docs/faults.md, "The fault catalogue"), e.g. reading + value, reading · (1 + value),
/// the last reading before the onset, or 0; `value_unit` empty when the mode takes no value.
struct SensorModeInfo {
    std::string_view name;
    /// The faulty reading from the true `reading`, the mode's `value` and `held`, the
    /// last reading before the onset.
    double (*transform)(double reading, double value, double held);
    std::string_view value_unit;
    double min_value;
    double max_value;
    std::string_view doc;
};

struct FaultSpec;

/// What a fault does to a landing; one of the three is set.
struct FaultEffect {
    /// A latent fault (present from touchdown, no onset): the edit of the true plant.
    void (*edit_plant)(Parameters& plant, const FaultSpec& fault) = nullptr;
    /// Each tick from the onset: the edit of the plant modifiers, made after the
    /// configuration's backup source has set them.
    void (*edit_modifiers)(PlantModifiers& modifiers, const FaultSpec& fault) = nullptr;
    /// A sensor fault: the reading it corrupts from the onset, by its mode's transform.
    double SensedSignals::*reading = nullptr;
};

struct FaultInfo {
    FaultKind kind;
    std::string_view id;
    std::string_view doc;
    FaultEffect effect;
    std::span<const SeverityInfo> severities;
    std::span<const SensorModeInfo> modes;       ///< sensor faults only
    /// The configuration whose backup component it breaks (inert elsewhere); nullopt:
    /// an ISBS component, present everywhere.
    std::optional<Configuration> component_of = std::nullopt;

    /// Present from touchdown; takes no onset.
    bool latent() const { return effect.edit_plant != nullptr; }
};

std::span<const FaultInfo> fault_catalogue();
const FaultInfo& fault_info(FaultKind kind);
const FaultInfo* find_fault(std::string_view id);

/// False when the fault breaks a component the configuration does not have: it is
/// inert there, and a landing with it is its own fault-free twin (docs/faults.md, "Twins and attributable outcomes").
bool fault_acts_in(FaultKind kind, Configuration configuration);

/// The ids, comma-separated, for error messages.
std::string_view fault_id_list();

}  // namespace isbs
