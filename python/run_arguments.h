#pragma once
// The keywords `simulate` and `simulate_many` share, as the command line's options:
// scenario (--scenario), set (--set), config (--config), runway (--runway) and faults
// (--fault), checked with the same messages (InputError, raised as ValueError).

#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "run.h"
#include "scenario.h"

namespace isbs::python {

/// The scenario `name_or_file` with `set` ({key: number or text}) applied as `--set
/// key=value` overrides, in the dict's order: they change the nominal model too.
Scenario load_scenario_arguments(const std::string& name_or_file, const std::optional<pybind11::dict>& set);

/// The run of `scenario`'s plant in `config` on `runway` (None: the scenario's) with `faults`.
RunSpec run_arguments(const Scenario& scenario, const std::string& config, const std::optional<std::string>& runway,
                      const std::vector<std::string>& faults);

/// Sets `inputs` ({key: what float() takes}) in `plant` only, each checked against its
/// allowed range, as a campaign's [inputs] set a run's plant (the controller keeps its model).
void apply_inputs(Parameters& plant, const std::optional<pybind11::dict>& inputs);

}  // namespace isbs::python
