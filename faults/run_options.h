#pragma once
// A run as the command line names it (`isbs simulate --config --runway --fault`, and
// the Python module's keywords): checked, with the option named in every error.

#include <span>
#include <string>

#include "run.h"

namespace isbs {

/// The run of `plant` in configuration `configuration` (an id, `--config`), on runway
/// condition `runway` (a name, `--runway`; empty: the scenario's own coefficients),
/// with `faults` (SPECs, `--fault`); InputError naming the option and the choices otherwise.
RunSpec make_run_spec(const Parameters& plant, const std::string& configuration, const std::string& runway,
                      std::span<const std::string> faults);

}  // namespace isbs
