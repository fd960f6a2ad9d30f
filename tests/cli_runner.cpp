#include "cli_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace isbs::test {

std::string make_temp_dir() {
    static std::atomic<int> counter{0};
    const auto dir = std::filesystem::temp_directory_path() /
                     ("isbs-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

CliRun run_isbs(const std::string& args, const std::string& directory) {
    const std::string dir = directory.empty() ? make_temp_dir() : directory;
    const std::string out_path = dir + "/.stdout", err_path = dir + "/.stderr";
    const std::string command = "cd '" + dir + "' && '" ISBS_EXECUTABLE "' " + args + " >'" + out_path + "' 2>'" +
                                err_path + "' </dev/null";
    const int status = std::system(command.c_str());
    if (status == -1 || !WIFEXITED(status)) throw std::runtime_error("cannot run: " + command);
    CliRun run{WEXITSTATUS(status), read_text(out_path), read_text(err_path)};
    std::filesystem::remove(out_path);
    std::filesystem::remove(err_path);
    return run;
}

}  // namespace isbs::test
