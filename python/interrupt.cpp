#include "interrupt.h"

#include <csignal>

#include <pybind11/pybind11.h>

namespace isbs::python {
namespace {

std::atomic<bool> g_interrupted{false};
int g_scopes = 0;                   ///< live scopes (changed with the GIL held)
struct sigaction g_python_handler;  ///< the handler the first scope replaced

extern "C" void on_interrupt(int) { g_interrupted.store(true); }

}  // namespace

InterruptScope::InterruptScope() {
    if (g_scopes++ > 0) return;
    g_interrupted.store(false);
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &g_python_handler);
}

InterruptScope::~InterruptScope() {
    if (--g_scopes == 0) sigaction(SIGINT, &g_python_handler, nullptr);
}

const std::atomic<bool>* InterruptScope::flag() const { return &g_interrupted; }

void InterruptScope::raise_if_interrupted(const std::string& message) const {
    if (!g_interrupted.load()) return;
    PyErr_SetString(PyExc_KeyboardInterrupt, message.c_str());
    throw pybind11::error_already_set();
}

}  // namespace isbs::python
