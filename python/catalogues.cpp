// isbs.parameters, isbs.faults, isbs.configurations, isbs.runways, isbs.outputs: the
// catalogues `isbs params`, `isbs faults` and `isbs configs` print, as data.

#include <pybind11/stl.h>

#include "bindings.h"
#include "configurations.h"
#include "fault_catalogue.h"
#include "parameter_table.h"
#include "run_arguments.h"
#include "run_record.h"
#include "runway_conditions.h"

namespace isbs::python {

namespace py = pybind11;

namespace {

py::str text(std::string_view value) { return {value.data(), value.size()}; }

py::dict parameters(const py::object& scenario_name, const py::object& set) {
    const Scenario scenario = load_scenario_arguments(scenario_name, set);
    py::dict table;
    for (const ParameterInfo& info : parameter_table())
        table[text(info.key)] = py::dict(py::arg("value") = info.get(scenario.parameters),
                                         py::arg("unit") = text(info.unit), py::arg("default") = info.default_value,
                                         py::arg("min") = info.min_value, py::arg("max") = info.max_value,
                                         py::arg("kind") = info.kind == ParameterKind::count ? "count" : "real", py::arg("doc") = text(info.doc));
    return table;
}

py::dict severities(const FaultInfo& fault) {
    py::dict table;
    for (const SeverityInfo& s : fault.severities)
        table[text(s.key)] = py::dict(py::arg("unit") = text(s.unit), py::arg("default") = s.default_value,
                                      py::arg("min") = s.min_value, py::arg("max") = s.max_value,
                                      py::arg("doc") = text(s.doc));
    return table;
}

py::dict modes(const FaultInfo& fault) {
    py::dict table;
    for (const SensorModeInfo& m : fault.modes) {
        py::dict mode(py::arg("value_unit") = m.value_unit.empty() ? py::object(py::none()) : text(m.value_unit),
                      py::arg("doc") = text(m.doc));
        if (!m.value_unit.empty()) {
            mode["min"] = m.min_value;
            mode["max"] = m.max_value;
        }
        table[text(m.name)] = mode;
    }
    return table;
}

py::dict faults() {
    py::dict catalogue;
    for (const FaultInfo& fault : fault_catalogue())
        catalogue[text(fault.id)] = py::dict(
            py::arg("doc") = text(fault.doc), py::arg("latent") = fault.latent(),
            py::arg("severities") = severities(fault), py::arg("modes") = modes(fault),
            py::arg("component_of") = fault.component_of ? py::object(text(configuration_info(*fault.component_of).id))
                                                         : py::object(py::none()));
    return catalogue;
}

py::dict configurations_table() {
    py::dict table;
    for (const ConfigurationInfo& c : configurations())
        table[text(c.id)] = py::dict(py::arg("figure") = text(c.figure), py::arg("doc") = text(c.doc),
                                     py::arg("parameter_prefix") = text(c.parameter_prefix));
    return table;
}

py::dict runways() {
    py::dict table;
    for (const RunwayCondition& c : runway_conditions())
        table[text(c.name)] = py::dict(py::arg("B") = c.coefficients.B, py::arg("C") = c.coefficients.C,
                                       py::arg("D") = c.coefficients.D, py::arg("E") = c.coefficients.E,
                                       py::arg("doc") = text(c.doc));
    return table;
}

std::vector<std::string> outputs() {
    std::vector<std::string> names;
    for (const ResultField& field : result_fields()) names.emplace_back(field.name);
    return names;
}

}  // namespace

void bind_catalogues(py::module_& module) {
    module.def("parameters", &parameters, py::arg("scenario") = "paper-sim", py::arg("set") = py::none(),
               R"doc(The parameter table (`isbs params`) with a scenario's values.

Returns {key: {'value', 'unit', 'default', 'min', 'max', 'kind', 'doc'}} in
the table's order; 'value' is the scenario's (with `set` applied, as simulate's).)doc");
    module.def("faults", &faults,
               R"doc(The fault catalogue (`isbs faults`).

Returns {id: {'doc', 'latent', 'severities': {key: {'unit', 'default', 'min', 'max',
'doc'}}, 'modes': {name: {'value_unit', 'doc'[, 'min', 'max']}}, 'component_of'}};
'component_of' is the configuration whose backup component the fault breaks, None
for an ISBS component. A fault spec is ID[:key=value[,key=value]][@ONSET_S].)doc");
    module.def("configurations", &configurations_table,
               R"doc(The redundancy configurations (`isbs configs`).

Returns {id: {'figure', 'doc', 'parameter_prefix'}}: the paper's figure and the
prefix of the configuration's keys in isbs.parameters() ('' for none).)doc");
    module.def("runways", &runways,
               R"doc(The runway conditions: {name: {'B', 'C', 'D', 'E', 'doc'}}, the magic-formula coefficients.)doc");
    module.def("outputs", &outputs,
               R"doc(The names simulate_many's `outputs` may hold: the per-run result columns of runs.csv.

'status' is the landing status as a number (0 ok, 1 not_stopped, 2 numerical_failure,
3 overrun), 'stopped' 1 or 0, and a result that is null in simulate's dict is NaN.)doc");
}

}  // namespace isbs::python
