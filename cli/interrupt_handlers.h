#pragma once
// Ctrl-C and SIGTERM for the commands that run landings (`run`, `plan`): while an
// InterruptHandlers lives, both signals set interrupt_requested() instead of killing
// the process, the work stops at its next landing or block, and the command exits 130
// (README's exit-code table); the default handlers again after.

#include <atomic>

namespace isbs::cli {

/// Set by SIGINT or SIGTERM while an InterruptHandlers lives.
const std::atomic<bool>& interrupt_requested();

class InterruptHandlers {
public:
    InterruptHandlers();   ///< clears the flag, installs the handlers
    ~InterruptHandlers();  ///< restores the default handlers
    InterruptHandlers(const InterruptHandlers&) = delete;
    InterruptHandlers& operator=(const InterruptHandlers&) = delete;
};

}  // namespace isbs::cli
