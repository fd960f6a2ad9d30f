#pragma once
// Runs the built `isbs` executable for end-to-end tests.

#include <string>

namespace isbs::test {

struct CliRun {
    int exit_code;
    std::string out;   ///< stdout
    std::string err;   ///< stderr
};

/// Runs `isbs ARGS` (ARGS as shell words) in `directory` (default: a fresh temp dir).
CliRun run_isbs(const std::string& args, const std::string& directory = "");

/// A fresh empty directory under the system temp directory.
std::string make_temp_dir();

/// The whole content of a file.
std::string read_text(const std::string& path);

}  // namespace isbs::test
