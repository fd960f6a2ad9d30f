#include "run_arguments.h"

#include "parameter_table.h"
#include "run_options.h"
#include "text.h"

namespace isbs::python {

namespace py = pybind11;

namespace {

/// `value` as Python's float() reads it (TypeError, ValueError otherwise).
double number(py::handle value) { return py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>(); }

}  // namespace

Scenario load_scenario_arguments(const std::string& name_or_file, const std::optional<py::dict>& set) {
    std::vector<std::string> overrides;
    if (set)
        for (const auto& [key, value] : *set) {
            // A number as its shortest exact text, so that the override is the value given.
            const std::string text =
                py::isinstance<py::str>(value) ? value.cast<std::string>() : shortest_text(number(value));
            overrides.push_back(key.cast<std::string>() + "=" + text);
        }
    return load_scenario(name_or_file, overrides);
}

RunSpec run_arguments(const Scenario& scenario, const std::string& config, const std::optional<std::string>& runway,
                      const std::vector<std::string>& faults) {
    return make_run_spec(scenario.parameters, config, runway.value_or(""), faults);
}

void apply_inputs(Parameters& plant, const std::optional<py::dict>& inputs) {
    if (!inputs) return;
    for (const auto& [key, value] : *inputs) set_parameter(plant, key.cast<std::string>(), number(value), {});
}

}  // namespace isbs::python
