// `isbs size`: the paper's sizing method (docs/model.md §11) applied to a scenario.

#include <iomanip>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "json_text.h"
#include "scenario_options.h"
#include "sizing.h"

namespace isbs::cli {
namespace {

struct SizeOptions {
    ScenarioOptions scenario;
    bool json = false;
};

int run_size(const SizeOptions& options) {
    const Scenario scenario = options.scenario.load();
    const Parameters& p = scenario.parameters;
    const SizingResult r = size_isbs(p);
    if (options.json) {
        nlohmann::ordered_json j;
        j["scenario"] = scenario.name;
        j["required_flow_m3ps"] = r.required_flow_m3ps;
        j["leakage_flow_m3ps"] = r.leakage_flow_m3ps;
        j["min_displacement_m3prev"] = r.min_displacement_m3prev;
        j["displacement_m3prev"] = p.pump.displacement_m3prev;
        j["displacement_ok"] = r.displacement_ok;
        j["deficit_start_time_s"] = r.deficit_start_time_s;
        j["deficit_volume_m3"] = r.deficit_volume_m3;
        j["min_gas_volume_m3"] = r.min_gas_volume_m3;
        j["gas_volume_m3"] = p.accumulator.gas_volume_m3;
        j["gas_volume_ok"] = r.gas_volume_ok;
        std::cout << json_text(j);
    } else {
        std::cout << std::fixed << std::setprecision(3) << "sizing of scenario " << scenario.name
                  << " (uniform deceleration from " << p.run.touchdown_speed_mps << " m/s in "
                  << p.sizing.stop_time_s << " s)\n"
                  << "  brake system need Q_f = Q_b + Q_c      " << r.required_flow_m3ps * 6e4 << " L/min ("
                  << "leakage " << r.leakage_flow_m3ps * 6e4 << " L/min)\n"
                  << "  pump displacement needed (Eq. 3)     " << r.min_displacement_m3prev * 1e6
                  << " cm^3/rev; scenario has " << p.pump.displacement_m3prev * 1e6 << ": "
                  << (r.displacement_ok ? "OK" : "TOO SMALL") << '\n'
                  << "  pump falls short from t_a            " << r.deficit_start_time_s << " s\n"
                  << "  accumulator must deliver (Eq. 4)     " << r.deficit_volume_m3 * 1e6 << " cm^3\n"
                  << "  accumulator gas volume needed        " << r.min_gas_volume_m3 * 1e6
                  << " cm^3; scenario has " << p.accumulator.gas_volume_m3 * 1e6 << ": "
                  << (r.gas_volume_ok ? "OK" : "TOO SMALL") << '\n';
    }
    return r.displacement_ok && r.gas_volume_ok ? 0 : 1;
}

}  // namespace

Command add_size(CLI::App& app) {
    auto options = std::make_shared<SizeOptions>();
    options->scenario.add_to(app);
    app.add_flag("--json", options->json, "print the result as one JSON object");
    return [options] { return run_size(*options); };
}

}  // namespace isbs::cli
