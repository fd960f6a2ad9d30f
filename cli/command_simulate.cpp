// `isbs simulate`: one landing, its result as text or JSON, optionally a trace.

#include <iomanip>
#include <iostream>
#include <memory>

#include "atomic_file.h"
#include "commands.h"
#include "configurations.h"
#include "json_text.h"
#include "landing.h"
#include "landing_json.h"
#include "run.h"
#include "run_options.h"
#include "scenario_options.h"
#include "trace.h"

namespace isbs::cli {
namespace {

struct SimulateOptions {
    ScenarioOptions scenario;
    std::string configuration = "isbs";
    std::string runway;
    std::vector<std::string> faults;
    std::string trace_path;
    long trace_every = 1;
    bool json = false;
    bool reference = false;
};

void print_text(const Scenario& scenario, const RunSpec& spec, const RunOutcome& outcome) {
    const LandingResult& r = outcome.landing;
    const auto line = [](const char* what, double value, const char* unit) {
        std::cout << "  " << std::left << std::setw(34) << what << std::right << std::setw(12) << std::fixed
                  << std::setprecision(3) << value << ' ' << unit << '\n';
    };
    const auto optional_line = [&](const char* what, const std::optional<double>& value, double scale,
                                   const char* unit) {
        if (value) line(what, *value * scale, unit);
        else std::cout << "  " << std::left << std::setw(34) << what << std::right << std::setw(12) << "-" << '\n';
    };
    std::cout << "scenario " << scenario.name << ", configuration " << configuration_info(spec.configuration).id
              << ", runway " << (spec.runway.empty() ? "as scenario" : spec.runway) << ": " << status_name(r.status)
              << (r.stopped ? ", stopped" : ", NOT stopped") << '\n';
    for (const auto& fault : spec.faults) std::cout << "  fault " << fault.text << '\n';
    line("stop time from touchdown", r.stop_time_s, "s");
    line("stop distance from touchdown", r.stop_distance_m, "m");
    optional_line("braking started at", r.brake_start_time_s, 1, "s");
    optional_line("braking time", r.brake_time_s, 1, "s");
    optional_line("braking distance", r.brake_distance_m, 1, "m");
    line("supply pressure peak", r.supply_pressure_peak_pa * 1e-6, "MPa");
    line("supply pressure at stop", r.supply_pressure_at_stop_pa * 1e-6, "MPa");
    optional_line("supply pressure min while braking", r.supply_pressure_min_braking_pa, 1e-6, "MPa");
    optional_line("brake pressure median (anti-skid)", r.brake_pressure_median_pa, 1e-6, "MPa");
    line("brake pressure max", r.brake_pressure_max_pa * 1e-6, "MPa");
    optional_line("slip mean (anti-skid)", r.slip_mean, 1, "");
    optional_line("slip max (anti-skid)", r.slip_max, 1, "");
    line("wheel lock time", r.wheel_lock_time_s, "s");
    line("pump shaft torque max", r.pump_torque_max_nm, "N*m");
    optional_line("accumulator-supply speed", r.accumulator_supply_speed_mps, 1, "m/s");
    optional_line("supply monitor tripped at", outcome.monitor_trip_time_s, 1, "s");
    line("pump energy", r.pump_energy_j * 1e-3, "kJ");
    std::cout << "  integrator: " << r.integrator.accepted_steps << " steps, " << r.integrator.rejected_steps
              << " rejected, " << r.integrator.jacobians << " Jacobians\n";
}

int run_simulate(const SimulateOptions& options) {
    const Scenario scenario = options.scenario.load();
    const Parameters& p = scenario.parameters;
    const RunSpec spec = make_run_spec(p, options.configuration, options.runway, options.faults);

    const IntegratorSettings settings = options.reference ? reference_integrator_settings() : integrator_settings(p);
    const ControllerDesign design = design_controller(p);
    LandingWorkspace workspace;
    RunOutcome outcome;
    if (options.trace_path.empty()) {
        outcome = simulate_run(spec, design, settings, workspace);
    } else {
        const Parameters plant = prepare_plant(spec);
        AtomicFile file(options.trace_path);
        TraceWriter trace(file.stream(), plant, options.trace_every);
        outcome = simulate_run(spec, design, settings, workspace, &trace);
        trace.finish();
        file.commit();
    }

    if (options.json)
        std::cout << json_text(run_json(scenario.name, spec, outcome));
    else
        print_text(scenario, spec, outcome);
    if (!options.trace_path.empty() && !options.json) std::cout << "trace written to " << options.trace_path << '\n';
    return 0;
}

}  // namespace

Command add_simulate(CLI::App& app) {
    auto options = std::make_shared<SimulateOptions>();
    options->scenario.add_to(app);
    app.add_option("--config", options->configuration, "redundancy configuration (`isbs configs` lists them)")
        ->capture_default_str();
    app.add_option("--runway", options->runway, "runway condition: dry, wet, snow, icy (default: the scenario's)");
    app.add_option("--fault", options->faults, "inject a fault: ID[:key=value[,key=value]][@ONSET_S] (repeatable; "
                                               "`isbs faults` lists them)")
        ->take_all();
    app.add_option("--trace", options->trace_path, "write a CSV time series of the landing to this file");
    app.add_option("--trace-every", options->trace_every, "write every N-th controller tick to the trace")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_flag("--json", options->json, "print the result as one JSON object");
    app.add_flag("--reference", options->reference,
                 "tight-tolerance reference integration (ROS3P, rtol 1e-9; slow)");
    return [options] { return run_simulate(*options); };
}

}  // namespace isbs::cli
