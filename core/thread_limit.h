#pragma once
// How many threads a caller may ask for, at every front door (`isbs … --threads N`,
// the Python module's `threads=`): 1 … kMaxThreads. Far above any machine's cores;
// each thread reserves its stack, so 100,000 exhaust an 8 GB address space and the
// process dies creating them (a segfault, or OpenMP's "Thread creation failed").

#include <string>

namespace isbs {

inline constexpr int kMaxThreads = 1024;

/// True when `threads` is a whole number from 1 to kMaxThreads.
constexpr bool thread_count_allowed(long long threads) { return threads >= 1 && threads <= kMaxThreads; }

/// The rule in a message's words: "a whole number from 1 to 1024".
inline std::string thread_count_rule() { return "a whole number from 1 to " + std::to_string(kMaxThreads); }

}  // namespace isbs
