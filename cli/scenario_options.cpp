#include "scenario_options.h"

namespace isbs::cli {

void ScenarioOptions::add_to(CLI::App& command) {
    command.add_option("--scenario", scenario, "built-in scenario name (paper-sim, paper-bench) or a scenario file")
        ->capture_default_str();
    command.add_option("--set", overrides, "override a parameter: key=value (repeatable; see `isbs params`)")
        ->take_all();
}

Scenario ScenarioOptions::load() const { return load_scenario(scenario, overrides); }

}  // namespace isbs::cli
