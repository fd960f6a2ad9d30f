#pragma once
// One fault of one landing: which, from when, how severe. Parsed from the command
// line's SPEC = ID[:key=value[,key=value]][@ONSET_S], e.g. `servo-leakage:k=10@20`,
// `wheel-speed-sensor:mode=bias,value=3@10`, `pump-wear:d=0.6`.

#include <array>
#include <string>
#include <string_view>

#include "fault_catalogue.h"

namespace isbs {

constexpr std::size_t kMaxSeverities = 2;

struct FaultSpec {
    FaultKind kind = FaultKind::pump_shaft_shear;
    double onset_s = 0.0;                       ///< from touchdown; 0 = present from the start
    std::array<double, kMaxSeverities> severity{};  ///< in the order of the catalogue's severities
    int mode = -1;                              ///< sensor faults: index into the catalogue's modes
    double mode_value = 0.0;                    ///< sensor faults: the mode's value (bias, scale)
    std::string text;                           ///< as the user wrote it

    const FaultInfo& info() const { return fault_info(kind); }
};

/// Parses and validates SPEC; InputError (key `--fault`) naming the culprit and the valid choices.
FaultSpec parse_fault_spec(std::string_view spec);

/// A fault with its catalogue defaults (sensor faults: their first mode, value 0).
FaultSpec default_fault(FaultKind kind);

/// Sets a named parameter of `fault` ("mode" and "value" for sensor faults, else a
/// severity key) after checking it; `where` says where the value came from.
void set_fault_parameter(FaultSpec& fault, std::string_view key, std::string_view value, const struct InputLocation& where);

/// Checks what depends on several parameters at once (a sensor mode and its value).
void validate_fault(const FaultSpec& fault, const InputLocation& where);

}  // namespace isbs
