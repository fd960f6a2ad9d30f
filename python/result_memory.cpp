#include "result_memory.h"

#include "input_error.h"
#include "memory_budget.h"
#include "text.h"

namespace isbs::python {

void check_fits_in_memory(double rows, double doubles_per_row, const char* what_a_row_holds) {
    const double needed = rows * doubles_per_row * static_cast<double>(sizeof(double));
    const MemoryLimit limit = available_memory();
    if (limit.bytes > 0 && needed > limit.bytes)
        throw InputError({"", 0, "values"}, significant_text(rows, 15) + " rows need " + gigabytes_text(needed) +
                                                " of memory (" + what_a_row_holds + ") and there are " +
                                                gigabytes_text(limit.bytes) + " (" + limit.source + ")");
}

}  // namespace isbs::python
