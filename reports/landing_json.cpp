#include "landing_json.h"

namespace isbs {
namespace {

nlohmann::ordered_json optional_number(const std::optional<double>& value) {
    return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json landing_json(const std::string& scenario, const LandingResult& r) {
    nlohmann::ordered_json j;
    j["scenario"] = scenario;
    j["stopped"] = r.stopped;
    j["status"] = std::string(status_name(r.status));
    j["stop_time_s"] = r.stop_time_s;
    j["stop_distance_m"] = r.stop_distance_m;
    j["brake_start_time_s"] = optional_number(r.brake_start_time_s);
    j["brake_time_s"] = optional_number(r.brake_time_s);
    j["brake_distance_m"] = optional_number(r.brake_distance_m);
    j["supply_pressure_peak_pa"] = r.supply_pressure_peak_pa;
    j["supply_pressure_at_stop_pa"] = r.supply_pressure_at_stop_pa;
    j["supply_pressure_min_braking_pa"] = optional_number(r.supply_pressure_min_braking_pa);
    j["brake_pressure_median_pa"] = optional_number(r.brake_pressure_median_pa);
    j["brake_pressure_max_pa"] = r.brake_pressure_max_pa;
    j["brake_pressure_min_antiskid_pa"] = optional_number(r.brake_pressure_min_antiskid_pa);
    j["slip_mean"] = optional_number(r.slip_mean);
    j["slip_max"] = optional_number(r.slip_max);
    j["wheel_lock_time_s"] = r.wheel_lock_time_s;
    j["pump_torque_max_nm"] = r.pump_torque_max_nm;
    j["accumulator_supply_speed_mps"] = optional_number(r.accumulator_supply_speed_mps);
    j["pump_energy_j"] = r.pump_energy_j;
    j["integrator_steps"] = r.integrator.accepted_steps;
    j["integrator_rejected_steps"] = r.integrator.rejected_steps;
    j["integrator_jacobians"] = r.integrator.jacobians;
    j["integrator_factorizations"] = r.integrator.factorizations;
    j["rhs_evaluations"] = r.integrator.rhs_evaluations;
    return j;
}

nlohmann::ordered_json run_json(const std::string& scenario, const RunSpec& spec, const RunOutcome& outcome) {
    nlohmann::ordered_json j = landing_json(scenario, outcome.landing);
    j["configuration"] = std::string(configuration_info(spec.configuration).id);
    j["runway"] = spec.runway.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(spec.runway);
    j["faults"] = nlohmann::ordered_json::array();
    for (const auto& fault : spec.faults) j["faults"].push_back(fault.text);
    j["monitor_trip_time_s"] = optional_number(outcome.monitor_trip_time_s);
    return j;
}

}  // namespace isbs
