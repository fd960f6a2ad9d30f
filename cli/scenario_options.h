#pragma once
// `--scenario NAME|FILE` and `--set key=value`, shared by every command that
// runs a scenario.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "scenario.h"

namespace isbs::cli {

struct ScenarioOptions {
    std::string scenario = "paper-sim";
    std::vector<std::string> overrides;

    void add_to(CLI::App& command);
    /// The scenario with the overrides applied (they change the nominal model too).
    Scenario load() const;
};

}  // namespace isbs::cli
