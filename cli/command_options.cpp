#include "command_options.h"

#include <algorithm>
#include <charconv>
#include <thread>

#include "batch_landing.h"
#include "memory_budget.h"
#include "thread_limit.h"

namespace isbs::cli {

void add_threads_option(CLI::App& app, int& threads, const std::string& help) {
    app.add_option("--threads", threads, help)->check(CLI::Validator(
        [](std::string& text) -> std::string {
            int value = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
            if (error != std::errc() || end != text.data() + text.size() || !thread_count_allowed(value))
                return thread_count_rule() + ", got '" + text + "'";
            return thread_stacks_problem(value);
        },
        "1 … " + std::to_string(kMaxThreads)));
}

int threads_or_all_cores(int threads) {
    return threads > 0 ? threads : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

void add_lanes_option(CLI::App& app, int& width) {
    std::string choices;
    for (const int w : available_lane_widths()) choices += (choices.empty() ? "" : ", ") + std::to_string(w);
    app.add_option("--lanes", width,
                   "landings integrated at once in SIMD lanes (" + choices + "; default the widest, " +
                       std::to_string(widest_lane_width()) + "); the results are the same bits at every width")
        ->check(CLI::Validator(
            [choices](std::string& text) -> std::string {
                int value = 0;
                const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
                if (error == std::errc() && end == text.data() + text.size() && lane_width_available(value)) return "";
                return "one of the lane widths this CPU runs (" + choices + "), got '" + text + "'";
            },
            choices));
}

}  // namespace isbs::cli
