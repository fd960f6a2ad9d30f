// One entry point for a whole campaign run (reports/campaign_run.h): `isbs run`, `isbs
// merge` of the campaign's shards and `isbs report` on its folder write the same files,
// byte for byte outside provenance (python/tests/test_run_campaign_files.py holds
// isbs.run_campaign to the same).

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "campaign_test_support.h"
#include "provenance_free.h"

using namespace isbs::test;

namespace {

/// The files a report rebuilds from the records; the rest a run or a merge writes.
constexpr const char* kReportFiles[] = {"report.html", "junit.xml", "cutsets.csv", "fault_trees.xml"};
constexpr const char* kExactFiles[] = {"runs.csv", "records.bin", "junit.xml", "cutsets.csv", "fault_trees.xml"};

/// Every output of folder `a` equals `b`'s, outside provenance.
void check_same_outputs(const std::string& a, const std::string& b) {
    for (const char* file : kExactFiles) {
        INFO(a << " and " << b << ": " << file);
        CHECK(read_text(a + "/" + file) == read_text(b + "/" + file));
    }
    CHECK(without_provenance(read_text(a + "/summary.json")) == without_provenance(read_text(b + "/summary.json")));
    CHECK(report_without_provenance(read_text(a + "/report.html")) ==
          report_without_provenance(read_text(b + "/report.html")));
}

void check_front_doors_agree(const std::string& campaign) {
    namespace fs = std::filesystem;
    const std::string dir = make_temp_dir();
    const std::string file = test_campaign(campaign);
    const int verdict = run_isbs("run " + file + " --out whole --threads 2", dir).exit_code;
    REQUIRE((verdict == 0 || verdict == 1));

    for (const char* shard : {"1/2", "2/2"})
        REQUIRE(run_isbs("run " + file + " --shard " + shard + " --out s" + shard[0] + " --threads 1", dir).exit_code ==
                0);
    CHECK(run_isbs("merge s1 s2 --out merged", dir).exit_code == verdict);
    check_same_outputs(dir + "/merged", dir + "/whole");

    // The report rebuilds its files from the records alone: they are removed first.
    fs::copy(dir + "/whole", dir + "/reported");
    for (const char* name : kReportFiles) fs::remove(dir + "/reported/" + name);
    CHECK(run_isbs("report reported", dir).exit_code == verdict);
    check_same_outputs(dir + "/reported", dir + "/whole");
    CHECK(read_text(dir + "/reported/report.html") == read_text(dir + "/whole/report.html"));
}

}  // namespace

TEST_CASE("isbs run, isbs merge of its shards and isbs report write the same files: monte-carlo", "[front-doors]") {
    check_front_doors_agree("determinism.toml");
}

TEST_CASE("isbs run, isbs merge of its shards and isbs report write the same files: stratified", "[front-doors]") {
    check_front_doors_agree("stratified.toml");
}

TEST_CASE("isbs run, isbs merge of its shards and isbs report write the same files: importance", "[front-doors]") {
    check_front_doors_agree("attribution-importance.toml");
}
