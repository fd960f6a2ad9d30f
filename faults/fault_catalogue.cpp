#include "fault_catalogue.h"

#include <array>
#include <string>

#include "enum_table.h"
#include "fault_spec.h"

namespace isbs {
namespace {

constexpr std::array<SeverityInfo, 1> kWear = {
    SeverityInfo{"d", "-", 0.3, 0.0, 0.999, "volumetric-efficiency loss: eta_v <- eta_v (1 - d), d in [0, 1)"}};
constexpr std::array<SeverityInfo, 1> kLeakage = {
    SeverityInfo{"k", "-", 5.0, 1.0, 1e4, "pilot-leakage multiplier: C_pilot <- k C_pilot"}};
constexpr std::array<SeverityInfo, 1> kPrecharge = {
    SeverityInfo{"f", "-", 1.0, 0.0, 1.0, "fraction of gas lost: p0 <- p0 (1 - f); f = 1 leaves no gas"}};
constexpr std::array<SeverityInfo, 1> kRelief = {
    SeverityInfo{"k_stuck", "m^3/(s*Pa)", 1e-12, 0.0, 1e-8, "extra flow to tank K_stuck p_s"}};

double biased(double reading, double value, double) { return reading + value; }
double scaled(double reading, double value, double) { return reading * (1.0 + value); }
double held(double, double, double last_before_onset) { return last_before_onset; }
double zero(double, double, double) { return 0.0; }

constexpr std::array<SensorModeInfo, 4> kWheelModes = {
    SensorModeInfo{"bias", biased, "rad/s", -1000, 1000, "w_m = w + value"},
    SensorModeInfo{"scale", scaled, "-", -1, 10, "w_m = w (1 + value)"},
    SensorModeInfo{"stuck", held, "", 0, 0, "w_m holds the last value read before the onset"},
    SensorModeInfo{"dropout", zero, "", 0, 0, "w_m reads 0"},
};
constexpr std::array<SensorModeInfo, 2> kGroundModes = {
    SensorModeInfo{"bias", biased, "m/s", -100, 100, "v_m = v + value"},
    SensorModeInfo{"scale", scaled, "-", -1, 10, "v_m = v (1 + value)"},
};

/// The effects, one per fault (docs/faults.md, "The fault catalogue").
constexpr FaultEffect kNoPumpDrive{.edit_modifiers = [](PlantModifiers& m, const FaultSpec&) { m.pump_drive_intact = false; }};
constexpr FaultEffect kWornPump{
    .edit_plant = [](Parameters& p, const FaultSpec& f) { p.pump.eta_volumetric *= 1.0 - f.severity[0]; }};
constexpr FaultEffect kPilotLeakage{
    .edit_modifiers = [](PlantModifiers& m, const FaultSpec& f) { m.pilot_leak_factor *= f.severity[0]; }};
constexpr FaultEffect kPrechargeLost{
    .edit_plant = [](Parameters& p, const FaultSpec& f) { p.accumulator.precharge_pa *= 1.0 - f.severity[0]; }};
constexpr FaultEffect kReliefOpen{
    .edit_modifiers = [](PlantModifiers& m, const FaultSpec& f) { m.extra_supply_leak_m3pspa += f.severity[0]; }};
constexpr FaultEffect kServoStarved{.edit_modifiers = [](PlantModifiers& m, const FaultSpec&) { m.servo_supply_blocked = true; }};
constexpr FaultEffect kWheelReading{.reading = &SensedSignals::wheel_speed_radps};
constexpr FaultEffect kGroundReading{.reading = &SensedSignals::ground_speed_mps};
constexpr FaultEffect kCentralUnpressurised{
    .edit_modifiers = [](PlantModifiers& m, const FaultSpec&) { m.central.supply_pressure_pa = 0.0; }};
constexpr FaultEffect kMotorDead{.edit_modifiers = [](PlantModifiers& m, const FaultSpec&) {
    m.motor_on = false;
    m.motor = {};
}};

constexpr std::array kCatalogue = {
    FaultInfo{FaultKind::pump_shaft_shear, "pump-shaft-shear",
              "the pump's drive shaft or gear shears: no pump flow, no pump torque", kNoPumpDrive, {}, {}},
    FaultInfo{FaultKind::pump_wear, "pump-wear", "worn pump: lower volumetric efficiency (latent)", kWornPump, kWear, {}},
    FaultInfo{FaultKind::servo_leakage, "servo-leakage", "pilot-stage / spool wear: more pilot leakage", kPilotLeakage,
              kLeakage, {}},
    FaultInfo{FaultKind::accumulator_precharge_loss, "accumulator-precharge-loss",
              "gas leaked out of the accumulator (latent)", kPrechargeLost, kPrecharge, {}},
    FaultInfo{FaultKind::relief_stuck_open, "relief-stuck-open", "the security valve sticks open: supply oil to tank",
              kReliefOpen, kRelief, {}},
    FaultInfo{FaultKind::shutoff_stuck_closed, "shutoff-stuck-closed",
              "the shut-off valve sticks closed: the servo-valve receives no oil from any source", kServoStarved, {}, {}},
    FaultInfo{FaultKind::wheel_speed_sensor, "wheel-speed-sensor", "the braked wheel's speed sensor misreads",
              kWheelReading, {}, kWheelModes},
    FaultInfo{FaultKind::ground_speed_sensor, "ground-speed-sensor", "the nose-wheel (ground speed) sensor misreads",
              kGroundReading, {}, kGroundModes},
    FaultInfo{FaultKind::central_hydraulic_loss, "central-hydraulic-loss",
              "the aircraft central hydraulic system is lost: the isbs+central fallback has no source",
              kCentralUnpressurised, {}, {}, Configuration::central},
    FaultInfo{FaultKind::backup_motor_fail, "backup-motor-fail", "the backup motor never engages", kMotorDead, {}, {},
              Configuration::backup_motor},
};

static_assert(indexed_by_kind(kCatalogue), "kCatalogue[i] must describe FaultKind i (fault_info indexes it)");
static_assert(kCatalogue.size() == static_cast<std::size_t>(FaultKind::backup_motor_fail) + 1);

}  // namespace

std::span<const FaultInfo> fault_catalogue() { return kCatalogue; }

const FaultInfo& fault_info(FaultKind kind) { return kCatalogue[static_cast<std::size_t>(kind)]; }

const FaultInfo* find_fault(std::string_view id) {
    for (const auto& info : kCatalogue)
        if (info.id == id) return &info;
    return nullptr;
}

bool fault_acts_in(FaultKind kind, Configuration configuration) {
    const std::optional<Configuration> component_of = fault_info(kind).component_of;
    return !component_of || *component_of == configuration;
}

std::string_view fault_id_list() {
    static const std::string list = [] {
        std::string ids;
        for (const auto& info : kCatalogue) ids += (ids.empty() ? "" : ", ") + std::string(info.id);
        return ids;
    }();
    return list;
}

}  // namespace isbs
