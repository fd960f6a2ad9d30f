#include "trace_columns.h"

#include <pybind11/numpy.h>

namespace isbs::python {

namespace py = pybind11;

py::dict TraceColumns::arrays() const {
    py::dict columns;
    const auto ticks = static_cast<py::ssize_t>(rows_.size());
    for (std::size_t c = 0; c < kTraceColumns; ++c) {
        py::array_t<double> column(ticks);
        auto values = column.mutable_unchecked<1>();
        for (py::ssize_t t = 0; t < ticks; ++t) values(t) = rows_[static_cast<std::size_t>(t)][c];
        columns[trace_column_names()[c]] = std::move(column);
    }
    return columns;
}

}  // namespace isbs::python
