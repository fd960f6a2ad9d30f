#include "interrupt.h"

#include <csignal>

#include <pybind11/pybind11.h>

namespace isbs::python {
namespace {

std::atomic<bool> g_interrupted{false};
int g_scopes = 0;                   ///< live scopes (changed with the GIL held)
struct sigaction g_python_handler;  ///< the handler the first scope replaced
bool g_replaced = false;            ///< false: SIGINT is ignored (a background job), and stays so

extern "C" void on_interrupt(int) { g_interrupted.store(true); }

}  // namespace

InterruptScope::InterruptScope() {
    if (g_scopes++ > 0) return;
    g_interrupted.store(false);
    sigaction(SIGINT, nullptr, &g_python_handler);
    g_replaced = g_python_handler.sa_handler != SIG_IGN;
    if (!g_replaced) return;
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
}

InterruptScope::~InterruptScope() {
    if (--g_scopes == 0 && g_replaced) sigaction(SIGINT, &g_python_handler, nullptr);
}

const std::atomic<bool>* InterruptScope::flag() const { return &g_interrupted; }

void InterruptScope::raise_if_interrupted(const std::string& message) const {
    if (!g_interrupted.load()) return;
    PyErr_SetString(PyExc_KeyboardInterrupt, message.c_str());
    throw pybind11::error_already_set();
}

}  // namespace isbs::python
