#include "threads.h"

#include <algorithm>
#include <string>
#include <thread>

#include "arguments.h"
#include "input_error.h"
#include "memory_budget.h"
#include "thread_limit.h"

namespace isbs::python {

namespace py = pybind11;

int thread_count(py::handle threads) {
    if (threads.is_none()) return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    const std::string expected = thread_count_rule() + " or None (every core)";
    if (is_bool(threads) || !PyIndex_Check(threads.ptr())) wrong_type("threads", expected, threads);
    const auto index = py::reinterpret_steal<py::object>(PyNumber_Index(threads.ptr()));
    if (!index) throw py::error_already_set();
    int overflow = 0;
    const long long count = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
    if (overflow != 0 || !thread_count_allowed(count))
        throw InputError({"", 0, "threads"}, thread_count_rule() + ", got " + py::str(index).cast<std::string>());
    if (const std::string problem = thread_stacks_problem(static_cast<int>(count)); !problem.empty())
        throw InputError({"", 0, "threads"}, problem);
    return static_cast<int>(count);
}

}  // namespace isbs::python
