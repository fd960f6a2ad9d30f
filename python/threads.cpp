#include "threads.h"

#include <algorithm>
#include <string>
#include <thread>

#include "input_error.h"

namespace isbs::python {

int thread_count(const std::optional<int>& threads) {
    if (!threads) return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    if (*threads < 1)
        throw InputError({"", 0, "threads"}, "a whole number of at least 1, got " + std::to_string(*threads));
    return *threads;
}

}  // namespace isbs::python
