#include "result_memory.h"

#include <sys/resource.h>
#include <unistd.h>

#include <string>

#include "input_error.h"
#include "text.h"

namespace isbs::python {

namespace {

std::string gigabytes_text(double bytes) { return significant_text(bytes / 1e9, 3) + " GB"; }

}  // namespace

void check_fits_in_memory(double rows, double doubles_per_row, const char* what_a_row_holds) {
    const double needed = rows * doubles_per_row * static_cast<double>(sizeof(double));
    double limit = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
    std::string source = "the machine's memory";
    struct rlimit address_space {};
    if (::getrlimit(RLIMIT_AS, &address_space) == 0 && address_space.rlim_cur != RLIM_INFINITY &&
        static_cast<double>(address_space.rlim_cur) < limit) {
        limit = static_cast<double>(address_space.rlim_cur);
        source = "the address-space limit, ulimit -v";
    }
    if (limit > 0 && needed > limit)
        throw InputError({"", 0, "values"}, significant_text(rows, 15) + " rows need " + gigabytes_text(needed) +
                                                " of memory (" + what_a_row_holds + ") and there are " +
                                                gigabytes_text(limit) + " (" + source + ")");
}

}  // namespace isbs::python
