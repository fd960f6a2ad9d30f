// The campaign's human and CI outputs: report.html is self-contained and complete,
// `isbs report` rebuilds it byte for byte, junit.xml has one test case per
// criterion, and the statistics section and summary.json match golden files.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

#include "campaign_test_support.h"

using isbs::test::read_text;
using isbs::test::run_isbs;
using isbs::test::test_campaign;

namespace {

/// One finished run of the determinism campaign, shared by the tests here.
const std::string& finished_dir() {
    static const std::string dir = [] {
        const std::string d = isbs::test::make_temp_dir();
        const auto run = run_isbs("run " + test_campaign("determinism.toml") + " --out out --threads 2", d);
        REQUIRE(run.exit_code == 0);
        return d + "/out";
    }();
    return dir;
}

std::string section(const std::string& html, const std::string& from, const std::string& to) {
    const auto start = html.find(from);
    const auto end = html.find(to, start);
    REQUIRE(start != std::string::npos);
    REQUIRE(end != std::string::npos);
    return html.substr(start, end - start);
}

std::string golden(const std::string& name) { return std::string(ISBS_SOURCE_DIR) + "/tests/golden/" + name; }

/// The golden file's text, or the actual text written next to it as NAME.actual for review.
void check_golden(const std::string& name, const std::string& actual) {
    const std::string expected = read_text(golden(name));
    if (expected != actual) {
        std::ofstream(golden(name) + ".actual") << actual;
        INFO("golden file " << name << " differs; the actual output is in " << golden(name) << ".actual");
        CHECK(expected == actual);
    }
}

}  // namespace

TEST_CASE("report.html is self-contained: no scripts, no external references", "[report]") {
    const std::string html = read_text(finished_dir() + "/report.html");
    REQUIRE(html.size() > 10000);
    CHECK_THAT(html, !Catch::Contains("<script") && !Catch::Contains("<link") && !Catch::Contains("@import"));
    CHECK_THAT(html, !Catch::Contains("src=") && !Catch::Contains("https:"));
    // The only URL allowed is the SVG namespace; url() only to ids within the page.
    const std::regex external("http://(?!www\\.w3\\.org/2000/svg)");
    CHECK_FALSE(std::regex_search(html, external));
    const std::regex url_ref("url\\((?!#)");
    CHECK_FALSE(std::regex_search(html, url_ref));
    CHECK_THAT(html, !Catch::Contains("NaN") && !Catch::Contains("nan,"));
}

TEST_CASE("report.html has every section, plot and worst run with its replay command", "[report]") {
    const std::string html = read_text(finished_dir() + "/report.html");
    for (const char* id : {"id=verdict", "id=campaign", "id=statistics", "id=plots", "id=worst", "id=provenance"})
        CHECK_THAT(html, Catch::Contains(id));
    for (const char* text : {"Stop distance, isbs", "Exceedance of stop distance", "Median brake pressure",
                             "Configuration comparison", "Per-fault breakdown", "Hazard classification",
                             "Single-failure check", "Paired comparison", "isbs replay "})
        CHECK_THAT(html, Catch::Contains(text));
    std::size_t plots = 0;
    for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) ++plots;
    CHECK(plots == 2 * 2 + 3 + 5 * 3);  // 2 per configuration, 3 comparisons, 3 traces per worst run
}

TEST_CASE("isbs report rebuilds report.html and junit.xml byte for byte from the records", "[report]") {
    const std::string dir = finished_dir();
    const std::string html = read_text(dir + "/report.html");
    const std::string junit = read_text(dir + "/junit.xml");
    std::filesystem::remove(dir + "/report.html");
    const auto run = run_isbs("report " + dir);
    REQUIRE(run.exit_code == 0);
    CHECK(read_text(dir + "/report.html") == html);
    CHECK(read_text(dir + "/junit.xml") == junit);
    CHECK(run_isbs("report " + isbs::test::make_temp_dir()).exit_code == 2);
}

TEST_CASE("junit.xml has the testsuite/testcase/failure shape with one test case per criterion", "[report][junit]") {
    const std::string dir = isbs::test::make_temp_dir();
    std::string text = read_text(test_campaign("determinism.toml"));
    text += "\n[[criteria]]\nname = \"stops within 10 m\"\nmetric = \"stop_distance_max_m\"\nmax = 10\n";
    std::ofstream(dir + "/c.toml") << text;
    REQUIRE(run_isbs("run c.toml --out out", dir).exit_code == 1);
    const std::string xml = read_text(dir + "/out/junit.xml");
    CHECK_THAT(xml, Catch::StartsWith("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites"));
    CHECK_THAT(xml, Catch::Contains("<testsuite name=\"determinism\" tests=\"4\" failures=\"2\""));
    std::size_t cases = 0, failures = 0;
    for (std::size_t at = xml.find("<testcase "); at != std::string::npos; at = xml.find("<testcase ", at + 1)) ++cases;
    for (std::size_t at = xml.find("<failure "); at != std::string::npos; at = xml.find("<failure ", at + 1)) ++failures;
    CHECK(cases == 4);  // 2 criteria × 2 configurations
    CHECK(failures == 2);
    CHECK_THAT(xml, Catch::Contains("name=\"stops within 10 m [isbs]\"") &&
                        Catch::Contains("message=\"stop_distance_max_m = ") && Catch::Contains(", limit max 10\""));
    CHECK_THAT(xml, Catch::EndsWith("</testsuite>\n</testsuites>\n"));
}

TEST_CASE("golden: the statistics section of report.html at fixed precision", "[report][golden]") {
    const std::string html = read_text(finished_dir() + "/report.html");
    check_golden("determinism-statistics.html", section(html, "<h2 id=statistics>", "<h2 id=plots>"));
}

TEST_CASE("golden: summary.json outside provenance", "[report][golden]") {
    std::string summary = read_text(finished_dir() + "/summary.json");
    const auto start = summary.find("  \"provenance\"");
    summary.erase(start, summary.find("},\n", start) + 3 - start);
    // The campaign file's path depends on where the repository is.
    summary = std::regex_replace(summary, std::regex("\"file\": \"[^\"]*\""), "\"file\": \"determinism.toml\"");
    check_golden("determinism-summary.json", summary);
}
