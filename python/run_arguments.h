#pragma once
// The keywords `simulate` and `simulate_many` share, as the command line's options:
// scenario (--scenario), set (--set), config (--config), runway (--runway) and faults
// (--fault), checked with the same messages (InputError, raised as ValueError), each
// converted from Python by arguments.h's rules (TypeError naming it).

#include <string>

#include <pybind11/pybind11.h>

#include "run.h"
#include "scenario.h"

namespace isbs::python {

/// The scenario `name_or_file` (a str) with `set` (None or {key: number or str}) applied
/// as `--set key=value` overrides, in the dict's order: they change the nominal model too.
Scenario load_scenario_arguments(pybind11::handle name_or_file, pybind11::handle set);

/// The run of `scenario`'s plant in `config` (a str) on `runway` (None: the scenario's)
/// with `faults` (a list of fault specs, each a str).
RunSpec run_arguments(const Scenario& scenario, pybind11::handle config, pybind11::handle runway,
                      pybind11::handle faults);

/// Sets `inputs` (None or {key: what float() takes}) in `plant` only, each checked against
/// its allowed range, as a campaign's [inputs] set a run's plant (the controller keeps its model).
void apply_inputs(Parameters& plant, pybind11::handle inputs);

}  // namespace isbs::python
