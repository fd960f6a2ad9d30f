// isbs.simulate_many: N landings in one call, in parallel, numpy in and out.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "interrupt.h"
#include "many_landings.h"
#include "run_arguments.h"
#include "threads.h"

namespace isbs::python {

namespace py = pybind11;

namespace {

/// The rows of `values`, an (N, len(keys)) float64 array of any strides (not copied).
LandingRows landing_rows(const std::vector<std::string>& keys, const py::array_t<double>& values) {
    if (values.ndim() != 2 || values.shape(1) != static_cast<py::ssize_t>(keys.size())) {
        std::string shape;
        for (py::ssize_t d = 0; d < values.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(values.shape(d));
        throw py::value_error("values: expected an (N, " + std::to_string(keys.size()) +
                              ") array, a column per key, got shape (" + shape + (values.ndim() == 1 ? ",)" : ")"));
    }
    constexpr auto size = static_cast<py::ssize_t>(sizeof(double));
    if (values.strides(0) % size != 0 || values.strides(1) % size != 0)
        throw py::value_error("values: strides not whole float64 steps; pass numpy.ascontiguousarray(values)");
    return {require_keys(keys), values.data(), static_cast<long>(values.shape(0)), values.strides(0) / size,
            values.strides(1) / size};
}

py::array_t<double> simulate_many(const std::vector<std::string>& keys, const py::array_t<double>& values,
                                  const std::string& scenario_name, const std::optional<py::dict>& set,
                                  const std::string& config, const std::optional<std::string>& runway,
                                  const std::vector<std::string>& faults, const std::optional<int>& threads,
                                  const std::vector<std::string>& output_names) {
    const LandingRows rows = landing_rows(keys, values);
    const std::vector<const ResultField*> outputs = require_outputs(output_names);
    const int thread_total = thread_count(threads);
    const Scenario scenario = load_scenario_arguments(scenario_name, set);
    const RunSpec spec = run_arguments(scenario, config, runway, faults);
    check_rows(rows);
    const ControllerDesign design = design_controller(scenario.parameters);
    const IntegratorSettings settings = integrator_settings(scenario.parameters);
    py::array_t<double> out({static_cast<py::ssize_t>(rows.rows), static_cast<py::ssize_t>(outputs.size())});
    double* out_data = out.mutable_data();
    const InterruptScope interrupt;
    {
        const py::gil_scoped_release release;
        simulate_rows(spec, design, settings, rows, outputs, out_data, thread_total, interrupt.flag());
    }
    interrupt.raise_if_interrupted("simulate_many interrupted");
    return out;
}

}  // namespace

void bind_simulate_many(py::module_& module) {
    module.def("simulate_many", &simulate_many, py::arg("keys"), py::arg("values"), py::kw_only(),
               py::arg("scenario") = "paper-sim", py::arg("set") = py::none(), py::arg("config") = "isbs",
               py::arg("runway") = py::none(), py::arg("faults") = std::vector<std::string>{},
               py::arg("threads") = py::none(), py::arg("outputs") = std::vector<std::string>{"stop_distance_m"},
               R"doc(Simulates N landings in one call, in parallel: row i of `values` sets `keys`.

keys     D parameter keys (isbs.parameters()), set in each landing's true plant only,
         as a campaign's [inputs] (the controller keeps the scenario's model): row i
         is simulate(inputs=dict(zip(keys, values[i])), ...)
values   an (N, D) array of float64 (read in place, any strides; other dtypes copied)
scenario, set, config, runway, faults: as simulate's, the same for every row
threads  OpenMP threads (None: every core); the results are the same bits at every count
outputs  K names from isbs.outputs() (default ['stop_distance_m'])

Returns an (N, K) float64 array: row i holds the outputs of landing i, bit for bit
what N simulate() calls give. The landings run W at a time in SIMD lanes, on the
campaign engine's path, with the GIL released; Ctrl-C stops them (KeyboardInterrupt).
Bad input (a key, a value out of its range, with its row) raises ValueError.)doc");
}

}  // namespace isbs::python
