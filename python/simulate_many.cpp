// isbs.simulate_many: N landings in one call, in parallel, numpy in and out.

#include <pybind11/numpy.h>

#include "arguments.h"
#include "bindings.h"
#include "interrupt.h"
#include "many_landings.h"
#include "result_memory.h"
#include "run_arguments.h"
#include "threads.h"

namespace isbs::python {

namespace py = pybind11;

namespace {

/// Raises the Python error being handled again as TypeError or ValueError (an
/// OverflowError too), its message after "values: ".
[[noreturn]] void values_error(const py::error_already_set& error) {
    const std::string message = "values: " + py::str(error.value()).cast<std::string>();
    if (error.matches(PyExc_TypeError)) throw py::type_error(message);
    throw py::value_error(message);
}

/// `values` as an (N, len(keys)) float64 array: a numpy array of float64 as it is (any
/// strides, not copied), any other array of real numbers, or what numpy.asarray makes
/// of a list, as a float64 copy. The shape, the dtype and the memory the copy and the
/// `outputs` results need are checked first (ValueError, TypeError naming `values`).
py::array_t<double> value_array(const py::object& values, std::size_t keys, std::size_t outputs) {
    py::array array;
    try {
        array = py::module_::import("numpy").attr("asarray")(values);
    } catch (const py::error_already_set& error) {
        values_error(error);  // a ragged nested list
    }
    const char kind = array.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u') {
        const std::string expected = "an (N, " + std::to_string(keys) + ") array of real numbers (floats or integers)";
        if (!py::isinstance<py::array>(values)) wrong_type("values", expected, values);
        throw py::type_error("values: expected " + expected + ", got dtype " + py::str(array.dtype()).cast<std::string>());
    }
    if (array.ndim() != 2 || array.shape(1) != static_cast<py::ssize_t>(keys)) {
        std::string shape;
        for (py::ssize_t d = 0; d < array.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(array.shape(d));
        throw py::value_error("values: expected an (N, " + std::to_string(keys) +
                              ") array, a column per key, got shape (" + shape + (array.ndim() == 1 ? ",)" : ")"));
    }
    const bool copied = !py::isinstance<py::array_t<double>>(array);
    const double per_row = static_cast<double>(outputs) + (copied ? static_cast<double>(keys) : 0.0);
    check_fits_in_memory(static_cast<double>(array.shape(0)), per_row,
                         copied ? "the float64 results and a float64 copy of the values"
                                : "the float64 results");
    try {
        return py::array_t<double>::ensure(array);
    } catch (const py::error_already_set& error) {
        values_error(error);
    }
}

/// The rows of `values`, an (N, len(keys)) float64 array of any strides (not copied).
LandingRows landing_rows(const std::vector<std::string>& keys, const py::array_t<double>& values) {
    constexpr auto size = static_cast<py::ssize_t>(sizeof(double));
    if (values.strides(0) % size != 0 || values.strides(1) % size != 0)
        throw py::value_error("values: strides not whole float64 steps; pass numpy.ascontiguousarray(values)");
    return {require_keys(keys), values.data(), static_cast<long>(values.shape(0)), values.strides(0) / size,
            values.strides(1) / size};
}

py::array_t<double> simulate_many(const py::object& key_list, const py::object& values, const py::object& scenario_name,
                                  const py::object& set, const py::object& config, const py::object& runway,
                                  const py::object& faults, const py::object& threads, const py::object& output_list) {
    const int thread_total = thread_count(threads);
    const std::vector<std::string> keys = text_list_argument(key_list, "keys");
    const std::vector<const ResultField*> outputs = require_outputs(text_list_argument(output_list, "outputs"));
    const py::array_t<double> value_table = value_array(values, keys.size(), outputs.size());
    const LandingRows rows = landing_rows(keys, value_table);
    const Scenario scenario = load_scenario_arguments(scenario_name, set);
    const RunSpec spec = run_arguments(scenario, config, runway, faults);
    const InterruptScope interrupt;
    {
        const py::gil_scoped_release release;
        check_rows(rows, interrupt.flag());
    }
    interrupt.raise_if_interrupted("simulate_many interrupted while checking the values");
    const ControllerDesign design = design_controller(scenario.parameters);
    const IntegratorSettings settings = integrator_settings(scenario.parameters);
    py::array_t<double> out({static_cast<py::ssize_t>(rows.rows), static_cast<py::ssize_t>(outputs.size())});
    double* out_data = out.mutable_data();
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
               py::arg("runway") = py::none(), py::arg("faults") = py::tuple(),
               py::arg("threads") = py::none(), py::arg("outputs") = py::make_tuple("stop_distance_m"),
               R"doc(Simulates N landings in one call, in parallel: row i of `values` sets `keys`.

keys     D parameter keys (isbs.parameters()), set in each landing's true plant only,
         as a campaign's [inputs] (the controller keeps the scenario's model): row i
         is simulate(inputs=dict(zip(keys, values[i])), ...)
values   an (N, D) array of real numbers: float64 read in place (any strides), other
         dtypes (integers, float32) and nested lists copied to float64
scenario, set, config, runway, faults: as simulate's, the same for every row
threads  OpenMP threads, 1 to 1024 (None: every core); the results are the same bits
         at every count
outputs  K names from isbs.outputs() (default ('stop_distance_m',))

Returns an (N, K) float64 array: row i holds the outputs of landing i, bit for bit
what N simulate() calls give. The landings run W at a time in SIMD lanes, on the
campaign engine's path, with the GIL released; Ctrl-C stops them (KeyboardInterrupt),
and the check of the values before them. Bad input (a key, a value out of its range or
not finite, with its row; a result too large for memory, refused before anything is
allocated) raises ValueError, an argument of the wrong type (a str for the list keys,
an array of str or complex numbers) TypeError naming it.)doc");
}

}  // namespace isbs::python
