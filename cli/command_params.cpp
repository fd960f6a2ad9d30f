// `isbs params`: the parameter table, optionally with a scenario's values.

#include <iomanip>
#include <iostream>
#include <memory>

#include "atomic_file.h"
#include "commands.h"
#include "parameter_table.h"
#include "scenario_options.h"
#include "text.h"

namespace isbs::cli {
namespace {

struct ParamsOptions {
    ScenarioOptions scenario;
    bool markdown = false;
};

int run_params(const ParamsOptions& options) {
    const Scenario scenario = options.scenario.load();
    if (options.markdown) {
        std::cout << "| key | unit | " << scenario.name << " | allowed range | meaning |\n|---|---|---|---|---|\n";
        for (const auto& info : parameter_table())
            std::cout << "| `" << info.key << "` | " << info.unit << " | " << shortest_text(info.get(scenario.parameters))
                      << " | [" << shortest_text(info.min_value) << ", " << shortest_text(info.max_value) << "] | "
                      << info.doc << " |\n";
        return 0;
    }
    std::cout << std::left << std::setw(36) << "key" << std::setw(18) << "unit" << std::setw(14) << scenario.name
              << std::setw(22) << "allowed range" << "meaning\n";
    for (const auto& info : parameter_table()) {
        const std::string range = "[" + shortest_text(info.min_value) + ", " + shortest_text(info.max_value) + "]";
        std::cout << std::setw(36) << info.key << std::setw(18) << info.unit << std::setw(14)
                  << shortest_text(info.get(scenario.parameters)) << std::setw(22) << range << info.doc << '\n';
    }
    return 0;
}

}  // namespace

Command add_params(CLI::App& app) {
    auto options = std::make_shared<ParamsOptions>();
    options->scenario.add_to(app);
    app.add_flag("--markdown", options->markdown, "print the table as Markdown");
    return [options] { return run_params(*options); };
}

}  // namespace isbs::cli
