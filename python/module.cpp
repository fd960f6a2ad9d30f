// The extension module isbs._isbs; the package isbs (isbs/__init__.py) re-exports it.
// Bad input — the InputError the command line reports with exit code 2 — raises
// ValueError with the same message; a failure of the machine (IoError, exit 3) OSError.

#include <pybind11/pybind11.h>

#include "bindings.h"
#include "input_error.h"
#include "version.h"

namespace py = pybind11;

PYBIND11_MODULE(_isbs, module) {
    module.doc() = "isbs: simulate landings of the integrated self-powered brake system and run its campaigns";
    module.attr("__version__") = ISBS_VERSION;
    module.attr("git_commit") = ISBS_GIT_COMMIT;
    py::register_exception_translator([](std::exception_ptr error) {
        try {
            if (error) std::rethrow_exception(error);
        } catch (const isbs::InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const isbs::IoError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        }
    });
    isbs::python::bind_catalogues(module);
    isbs::python::bind_simulate(module);
    isbs::python::bind_simulate_many(module);
    isbs::python::bind_campaign(module);
}
