#include "run_arguments.h"

#include "arguments.h"
#include "parameter_table.h"
#include "run_options.h"
#include "text.h"

namespace isbs::python {

namespace py = pybind11;

Scenario load_scenario_arguments(py::handle name_or_file, py::handle set) {
    const std::string scenario = text_argument(name_or_file, "scenario");
    std::vector<std::string> overrides;
    for (const auto& [key, value] : dict_argument(set, "set")) {
        require_parameter(key, {"", 0, key});  // the command line's message, before '=' in a key could split it
        // A number as its shortest exact text, so that the override is the value given.
        const std::string name = "set['" + key + "']";
        const std::string text =
            PyUnicode_Check(value.ptr()) ? text_argument(value, name) : shortest_text(number_argument(value, name));
        overrides.push_back(key + "=" + text);
    }
    return load_scenario(scenario, overrides);
}

RunSpec run_arguments(const Scenario& scenario, py::handle config, py::handle runway, py::handle faults) {
    return make_run_spec(scenario.parameters, text_argument(config, "config"),
                         optional_text_argument(runway, "runway").value_or(""), text_list_argument(faults, "faults"));
}

void apply_inputs(Parameters& plant, py::handle inputs) {
    for (const auto& [key, value] : dict_argument(inputs, "inputs"))
        set_parameter(plant, key, number_argument(value, "inputs['" + key + "']"), {});
}

}  // namespace isbs::python
