#include "command_options.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>

#include "input_error.h"

namespace isbs::cli {

void add_threads_option(CLI::App& app, int& threads, const std::string& help) {
    app.add_option("--threads", threads, help)->check(CLI::Validator(
        [](std::string& text) -> std::string {
            int value = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
            if (error == std::errc() && end == text.data() + text.size() && value >= 1 && value <= kMaxThreads)
                return "";
            return "a whole number from 1 to " + std::to_string(kMaxThreads) + ", got '" + text + "'";
        },
        "1 … " + std::to_string(kMaxThreads)));
}

void prepare_output_folder(const std::string& folder) {
    namespace fs = std::filesystem;
    std::error_code error;
    if (fs::exists(folder, error) && !fs::is_directory(folder, error))
        throw InputError({folder, 0, "--out"}, "not a folder (a file is in the way)");
    fs::create_directories(folder, error);
    if (error) throw InputError({folder, 0, "--out"}, "cannot create the output folder: " + error.message());
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
        throw InputError({folder, 0, "--out"}, std::string("cannot write into the output folder: ") + std::strerror(errno));
}

}  // namespace isbs::cli
