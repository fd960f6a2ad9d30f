#pragma once
// The `threads` keyword of simulate_many and run_campaign: the command line's rule
// for --threads (thread_limit.h), checked before any work starts.

#include <pybind11/pybind11.h>

namespace isbs::python {

/// Every core for None; an int (a numpy integer too) from 1 to kMaxThreads as itself;
/// ValueError "threads: a whole number from 1 to 1024, got N" for any other int,
/// TypeError for anything else (a float, a str, a bool).
int thread_count(pybind11::handle threads);

}  // namespace isbs::python
