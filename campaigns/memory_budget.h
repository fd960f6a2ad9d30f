#pragma once
// What a campaign will hold in memory, checked against this machine before any work:
// a campaign that cannot fit is bad input (InputError, exit 2) up front, not an
// out-of-memory failure (exit 3) hours in.

#include <string>

#include "input_error.h"

namespace isbs {

/// The memory this process may use, in bytes: the least of the machine's physical
/// memory, the address-space limit (ulimit -v) and the cgroup's memory.max (a batch
/// job's allocation); 0 when none of them says.
double available_memory_bytes();

/// "1.23 GB": a byte count as the messages print it.
std::string gigabytes_text(double bytes);

/// InputError at `where` when `needed_bytes` exceed available_memory_bytes(): "`what` need
/// about X GB of memory and this process may use Y GB (`remedy`)".
void check_fits_in_memory(const InputLocation& where, const std::string& what, double needed_bytes,
                          const std::string& remedy);

}  // namespace isbs
