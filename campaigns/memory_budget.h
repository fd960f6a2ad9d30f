#pragma once
// What a campaign will hold in memory, checked against this machine before any work:
// a campaign that cannot fit is bad input (InputError, exit 2) up front, not an
// out-of-memory failure (exit 3) hours in.

#include <string>

#include "input_error.h"

namespace isbs {

/// The memory this process may use: the least of the machine's physical memory, the
/// address-space limit (ulimit -v) and the cgroup's memory.max (a batch job's
/// allocation), and which of them it is; 0 bytes when none of them says.
struct MemoryLimit {
    double bytes = 0;
    std::string source;  ///< "the machine's memory", "the address-space limit, ulimit -v", "the cgroup's memory.max"
};
MemoryLimit available_memory();

/// "1.23 GB": a byte count as the messages print it.
std::string gigabytes_text(double bytes);

/// InputError at `where` when `needed_bytes` exceed available_memory(): "`what` need
/// about X GB of memory and this process may use Y GB (its source): `remedy`".
void check_fits_in_memory(const InputLocation& where, const std::string& what, double needed_bytes,
                          const std::string& remedy);

/// "" when `threads` threads' stacks fit in the address-space limit (ulimit -v), else
/// why not: each thread reserves a stack of the soft stack limit (ulimit -s; 8 MiB
/// when unlimited, glibc's and OpenMP's usual size), so 1024 threads take 8.6 GB of
/// address space, and past the limit OpenMP kills the process creating them.
std::string thread_stacks_problem(int threads);

}  // namespace isbs
