#include "memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "text.h"

namespace isbs {

namespace {

/// The cgroup v2 limit of this process's group ("max" or absent: none).
double cgroup_memory_limit_bytes() {
    std::ifstream file("/sys/fs/cgroup/memory.max");
    double limit = 0;
    return file >> limit ? limit : 0.0;
}

}  // namespace

MemoryLimit available_memory() {
    MemoryLimit limit;
    const auto least = [&](double bytes, const char* source) {
        if (bytes > 0 && (limit.bytes == 0 || bytes < limit.bytes)) limit = {bytes, source};
    };
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page_bytes = ::sysconf(_SC_PAGESIZE);
    if (pages > 0 && page_bytes > 0)
        least(static_cast<double>(pages) * static_cast<double>(page_bytes), "the machine's memory");
    rlimit address_space{};
    if (::getrlimit(RLIMIT_AS, &address_space) == 0 && address_space.rlim_cur != RLIM_INFINITY)
        least(static_cast<double>(address_space.rlim_cur), "the address-space limit, ulimit -v");
    least(cgroup_memory_limit_bytes(), "the cgroup's memory.max");
    return limit;
}

std::string gigabytes_text(double bytes) { return significant_text(bytes / 1e9, 3) + " GB"; }

void check_fits_in_memory(const InputLocation& where, const std::string& what, double needed_bytes,
                          const std::string& remedy) {
    const MemoryLimit limit = available_memory();
    if (limit.bytes > 0 && needed_bytes > limit.bytes)
        throw InputError(where, what + " need about " + gigabytes_text(needed_bytes) +
                                    " of memory and this process may use " + gigabytes_text(limit.bytes) + " (" +
                                    limit.source + "): " + remedy);
}

std::string thread_stacks_problem(int threads) {
    rlimit address_space{}, stack{};
    if (::getrlimit(RLIMIT_AS, &address_space) != 0 || address_space.rlim_cur == RLIM_INFINITY) return "";
    constexpr double kUnlimitedStackBytes = 8.0 * 1024 * 1024;
    const double stack_bytes = ::getrlimit(RLIMIT_STACK, &stack) == 0 && stack.rlim_cur != RLIM_INFINITY
                                   ? static_cast<double>(stack.rlim_cur)
                                   : kUnlimitedStackBytes;
    const double needed = threads * stack_bytes;
    if (needed < static_cast<double>(address_space.rlim_cur)) return "";
    return std::to_string(threads) + " threads reserve " + gigabytes_text(needed) + " of stack (ulimit -s each) and " +
           "the address-space limit, ulimit -v, is " + gigabytes_text(static_cast<double>(address_space.rlim_cur)) +
           ": fewer threads";
}

}  // namespace isbs
