#pragma once
// Ctrl-C during a long call that has released the GIL (simulate_many, run_campaign):
// while an InterruptScope lives, SIGINT sets a flag that the C++ work polls (it stops
// taking new landings) instead of waiting for Python's handler, which only runs once
// the call returns. Python's handler is back when the last scope ends. Scopes are made
// and ended with the GIL held, so nested and concurrent calls share one handler.

#include <atomic>
#include <string>

namespace isbs::python {

class InterruptScope {
public:
    InterruptScope();
    ~InterruptScope();
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;

    /// Set by SIGINT while the scope lives.
    const std::atomic<bool>* flag() const;
    /// Raises KeyboardInterrupt(message) when SIGINT came (the GIL held).
    void raise_if_interrupted(const std::string& message) const;
};

}  // namespace isbs::python
