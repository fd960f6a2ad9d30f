// Bad campaign files: each file of tests/bad_campaigns has exactly one defect and a
// first line `# expect: <what()>` ({file} standing for the path given to load_campaign);
// the parser must reject it with exactly that message. The campaigns shipped in
// campaigns/ must load, and `isbs run` on a bad file must exit 2 without writing anything.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "campaign_file.h"
#include "cli_runner.h"
#include "input_error.h"

namespace {

const std::string kBadDirectory = ISBS_SOURCE_DIR "/tests/bad_campaigns";
const std::string kGoodDirectory = ISBS_SOURCE_DIR "/campaigns";

/// The *.toml files of `directory`, sorted by name.
std::vector<std::string> toml_files(const std::string& directory) {
    std::vector<std::string> paths;
    for (const auto& entry : std::filesystem::directory_iterator(directory))
        if (entry.is_regular_file() && entry.path().extension() == ".toml") paths.push_back(entry.path().string());
    std::sort(paths.begin(), paths.end());
    return paths;
}

/// The text after "# expect: " on the first line, with every {file} replaced by `path`;
/// empty when the first line is not an expect line.
std::string expected_message(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string prefix = "# expect: ";
    if (line.rfind(prefix, 0) != 0) return "";
    std::string message = line.substr(prefix.size());
    const std::string placeholder = "{file}";
    for (std::size_t at = message.find(placeholder); at != std::string::npos;
         at = message.find(placeholder, at + path.size()))
        message.replace(at, placeholder.size(), path);
    return message;
}

}  // namespace

TEST_CASE("campaign errors: every bad campaign file is rejected with its expected message", "[campaign][errors]") {
    const std::vector<std::string> paths = toml_files(kBadDirectory);
    REQUIRE(paths.size() >= 25);
    for (const std::string& path : paths) {
        INFO(path);
        const std::string expected = expected_message(path);
        REQUIRE_FALSE(expected.empty());  // the first line must be `# expect: ...`
        std::string actual;
        bool threw_input_error = false;
        try {
            (void)isbs::load_campaign(path);
        } catch (const isbs::InputError& error) {
            threw_input_error = true;
            actual = error.what();
        } catch (const std::exception& error) {
            actual = std::string("not an InputError: ") + error.what();
        }
        CHECK(threw_input_error);
        CHECK(actual == expected);
    }
}

TEST_CASE("campaign errors: the campaigns shipped in campaigns/ load", "[campaign]") {
    const std::vector<std::string> paths = toml_files(kGoodDirectory);
    REQUIRE_FALSE(paths.empty());
    for (const std::string& path : paths) {
        INFO(path);
        CHECK_NOTHROW(isbs::load_campaign(path));
    }
}

TEST_CASE("campaign errors: isbs run on a bad campaign exits 2 and writes no output", "[campaign][errors][cli]") {
    const std::string bad = kBadDirectory + "/12-runs-zero.toml";
    REQUIRE(std::filesystem::is_regular_file(bad));
    const std::string dir = isbs::test::make_temp_dir();
    const auto run = isbs::test::run_isbs("run '" + bad + "' --out out/x", dir);
    INFO(run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains("isbs: error: "));
    CHECK_THAT(run.err, Catch::Contains("campaign.runs: value 0 out of range"));
    CHECK_FALSE(std::filesystem::exists(std::filesystem::path(dir) / "out"));
    std::filesystem::remove_all(dir);
}
