#pragma once
// The `threads` keyword of simulate_many and run_campaign.

#include <optional>

namespace isbs::python {

/// `threads`, or every core when None; InputError (raised as ValueError) when below 1.
int thread_count(const std::optional<int>& threads);

}  // namespace isbs::python
