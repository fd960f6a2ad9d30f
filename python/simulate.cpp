// isbs.simulate: one landing, the fields of `isbs simulate --json`, optionally its trace.

#include "arguments.h"
#include "bindings.h"
#include "json_object.h"
#include "landing_json.h"
#include "run_arguments.h"
#include "trace_columns.h"

namespace isbs::python {

namespace py = pybind11;

namespace {

py::dict simulate(const py::object& scenario_name, const py::object& set, const py::object& inputs,
                  const py::object& config, const py::object& runway, const py::object& faults,
                  const py::object& trace_flag, const py::object& reference_flag) {
    const bool trace = flag_argument(trace_flag, "trace");
    const bool reference = flag_argument(reference_flag, "reference");
    const Scenario scenario = load_scenario_arguments(scenario_name, set);
    const Parameters& p = scenario.parameters;
    RunSpec spec = run_arguments(scenario, config, runway, faults);
    apply_inputs(spec.plant, inputs);
    const IntegratorSettings settings = reference ? reference_integrator_settings() : integrator_settings(p);
    const ControllerDesign design = design_controller(p);
    const Parameters plant = prepare_plant(spec);
    TraceColumns columns(plant);
    LandingWorkspace workspace;
    RunOutcome outcome;
    {
        const py::gil_scoped_release release;
        outcome = simulate_run(spec, design, settings, workspace, trace ? &columns : nullptr);
    }
    auto result = to_python(run_json(scenario.name, spec, outcome)).cast<py::dict>();
    if (trace) result["trace"] = columns.arrays();
    return result;
}

}  // namespace

void bind_simulate(py::module_& module) {
    module.def("simulate", &simulate, py::arg("scenario") = "paper-sim", py::arg("set") = py::none(),
               py::arg("inputs") = py::none(), py::arg("config") = "isbs", py::arg("runway") = py::none(),
               py::arg("faults") = py::tuple(), py::arg("trace") = false,
               py::arg("reference") = false,
               R"doc(Simulates one landing, as `isbs simulate --json` does.

scenario   built-in name (paper-sim, paper-bench) or a scenario file (--scenario)
set        {key: value} overrides of the scenario (--set key=value): they change the
           controller's nominal model too
inputs     {key: value} set in the true plant only, as a campaign's [inputs] (the
           controller keeps the scenario's model): what simulate_many varies
config     redundancy configuration id (--config; isbs.configurations())
runway     runway condition (--runway: dry, wet, snow, icy); None: the scenario's
faults     fault specs ID[:key=value[,key=value]][@ONSET_S] (--fault; isbs.faults())
trace      add 'trace': {column: numpy array}, every controller tick (--trace CSV columns)
reference  the tight-tolerance reference integration (--reference; slow)

Returns a dict with the fields of `isbs simulate --json` (None for null). Bad input
raises ValueError with the command line's message; an argument of the wrong type
(bytes for a str, a str for the list faults, a dict key that is not a str) TypeError
naming it.)doc");
}

}  // namespace isbs::python
