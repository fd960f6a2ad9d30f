// Every number a campaign writes is finite, or a null that says why: campaigns with
// their fault probabilities at the smallest one a campaign takes (1e-30) and at 1
// write no NaN or infinity into any output, and every null of summary.json is one of
// the documented ones (reports/README.md "Nulls").

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "campaign_test_support.h"

namespace {

using isbs::test::read_text;
using isbs::test::run_isbs;
using isbs::test::test_campaign;

/// A null is documented when its object says why: a statistic of a distribution of no
/// run (n = 0), an sd of fewer than two, a value beside its "undefined" reason, or a
/// paired difference's mean and bounds (reports/README.md "Nulls").
void check_nulls(const nlohmann::json& node, const std::string& path) {
    if (!node.is_object() && !node.is_array()) return;
    for (auto it = node.begin(); it != node.end(); ++it) {
        const std::string key = node.is_object() ? it.key() : std::to_string(&*it - &node.front());
        const std::string at = path + "." + key;
        if (it->is_null()) {
            INFO(at);
            const auto n = node.is_object() && node.contains("n") ? node["n"].get<long>() : -1;
            const bool documented = (n == 0) || (key == "sd" && n >= 0 && n < 2) ||
                                    (key == "value" && node.contains("undefined")) ||
                                    ((key == "mean" || key == "ci_low" || key == "ci_high") && node.contains("pairs"));
            CHECK(documented);
        }
        check_nulls(*it, at);
    }
}

/// Every output file of `folder` but the binary records holds no NaN or infinity.
void check_finite_outputs(const std::string& folder) {
    const std::regex not_finite(R"((^|[^A-Za-z])-?(nan|inf|infinity)([^A-Za-z]|$))", std::regex::icase);
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        if (entry.path().extension() == ".bin") continue;
        INFO(entry.path().string());
        std::ifstream in(entry.path());
        std::string line;
        for (int number = 1; std::getline(in, line); ++number) {
            INFO("line " << number << ": " << line.substr(0, 200));
            CHECK_FALSE(std::regex_search(line, not_finite));
        }
    }
    check_nulls(nlohmann::json::parse(read_text(folder + "/summary.json")), "");
}

/// The test campaign `name` with every fault probability set to `probability`, written into `dir`.
std::string with_probabilities(const std::string& dir, const std::string& name, const std::string& probability) {
    const std::string text = std::regex_replace(read_text(test_campaign(name)), std::regex("\nprobability = [^\n]*"),
                                                "\nprobability = " + probability);
    const std::string path = dir + "/" + probability + "-" + name;
    std::ofstream(path) << text;
    return path;
}

}  // namespace

TEST_CASE("outputs: no NaN or infinity at the smallest and largest fault probabilities", "[campaign][outputs]") {
    const std::string dir = isbs::test::make_temp_dir();
    int checked = 0;
    // Stratified, monte-carlo with a target allocation, and importance sampling.
    for (const char* name : {"attribution.toml", "target-allocation.toml", "attribution-importance.toml"}) {
        for (const char* probability : {"1e-30", "1"}) {
            INFO(name << " with fault probabilities " << probability);
            const std::string file = with_probabilities(dir, name, probability);
            const std::string out = dir + "/out-" + probability + "-" + name;
            const auto run = run_isbs("run " + file + " --out " + out, dir);
            INFO(run.err);
            if (run.exit_code == 2) {  // a campaign these probabilities make impossible says why, and writes nothing
                CHECK_THAT(run.err, Catch::StartsWith("isbs: error: " + file + ":"));
                CHECK_FALSE(std::filesystem::exists(out));
                continue;
            }
            REQUIRE((run.exit_code == 0 || run.exit_code == 1));
            check_finite_outputs(out);
            ++checked;
        }
    }
    CHECK(checked >= 5);
}
