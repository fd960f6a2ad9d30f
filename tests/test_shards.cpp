// Shards for batch schedulers: merged shards give the same bytes as one process
// (outside provenance), and merge refuses missing, duplicated and foreign shards.

#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <tuple>

#include "block_records.h"
#include "campaign_test_support.h"
#include "checkpoint.h"
#include "provenance_free.h"

using isbs::test::read_text;
using isbs::test::report_without_provenance;
using isbs::test::run_isbs;
using isbs::test::test_campaign;
using isbs::test::without_provenance;

namespace {

void check_merge_equals_single(const std::string& campaign, int shards) {
    const std::string dir = isbs::test::make_temp_dir();
    REQUIRE(run_isbs("run " + test_campaign(campaign) + " --out whole", dir).exit_code == 0);
    std::string folders;
    for (int k = 1; k <= shards; ++k) {
        const std::string shard = std::to_string(k) + "/" + std::to_string(shards);
        REQUIRE(run_isbs("run " + test_campaign(campaign) + " --shard " + shard + " --out s" + std::to_string(k) +
                             " --threads 1",
                         dir)
                    .exit_code == 0);
        CHECK_THAT(read_text(dir + "/s" + std::to_string(k) + "/shard.json"), Catch::Contains("\"shard\": " + std::to_string(k)));
        folders += " s" + std::to_string(k);
    }
    REQUIRE(run_isbs("merge" + folders + " --out merged", dir).exit_code == 0);
    // The merged provenance adds the shards' wall times up (each manifest records its own).
    double shards_wall_time_s = 0;
    for (int k = 1; k <= shards; ++k)
        shards_wall_time_s += nlohmann::json::parse(read_text(dir + "/s" + std::to_string(k) + "/shard.json"))
                                  .at("wall_time_s")
                                  .get<double>();
    const auto provenance = nlohmann::json::parse(read_text(dir + "/merged/summary.json")).at("provenance");
    CHECK(provenance.at("shards") == shards);
    CHECK(provenance.at("shards_wall_time_s").get<double>() == Approx(shards_wall_time_s).epsilon(1e-12));
    CHECK(read_text(dir + "/merged/runs.csv") == read_text(dir + "/whole/runs.csv"));
    CHECK(without_provenance(read_text(dir + "/merged/summary.json")) ==
          without_provenance(read_text(dir + "/whole/summary.json")));
    for (const char* file : {"/junit.xml", "/cutsets.csv", "/fault_trees.xml"})
        CHECK(read_text(dir + "/merged" + file) == read_text(dir + "/whole" + file));
    CHECK(report_without_provenance(read_text(dir + "/merged/report.html")) ==
          report_without_provenance(read_text(dir + "/whole/report.html")));
}

}  // namespace

TEST_CASE("two and three merged shards equal one process: monte-carlo", "[shards]") {
    check_merge_equals_single("determinism.toml", 2);
    check_merge_equals_single("determinism.toml", 3);
}

TEST_CASE("two and three merged shards equal one process: stratified", "[shards]") {
    check_merge_equals_single("stratified.toml", 2);
    check_merge_equals_single("stratified.toml", 3);
}

TEST_CASE("two and three merged shards equal one process: stratified with runs allocated to a target", "[shards]") {
    check_merge_equals_single("target-allocation.toml", 2);
    check_merge_equals_single("target-allocation.toml", 3);
}

TEST_CASE("merge refuses a missing, a duplicated and a foreign shard, naming it", "[shards][errors]") {
    const std::string dir = isbs::test::make_temp_dir();
    for (int k = 1; k <= 3; ++k)
        REQUIRE(run_isbs("run " + test_campaign("determinism.toml") + " --shard " + std::to_string(k) + "/3 --out s" +
                             std::to_string(k),
                         dir)
                    .exit_code == 0);
    REQUIRE(run_isbs("run " + test_campaign("stratified.toml") + " --shard 1/1 --out other", dir).exit_code == 0);

    const auto missing = run_isbs("merge s1 s3 --out m", dir);
    CHECK(missing.exit_code == 2);
    CHECK_THAT(missing.err, Catch::Contains("a missing shard: runs 16-31 are in none of the folders given"));
    const auto duplicate = run_isbs("merge s1 s2 s3 s2 --out m", dir);
    CHECK(duplicate.exit_code == 2);
    CHECK_THAT(duplicate.err, Catch::Contains("s2: a duplicate shard: its runs 16-31 are also in s2"));
    const auto foreign = run_isbs("merge s1 s2 s3 other --out m", dir);
    CHECK(foreign.exit_code == 2);
    CHECK_THAT(foreign.err, Catch::Contains("other: a foreign shard: it belongs to campaign file"));
    CHECK(run_isbs("merge s1 --out m --campaign nowhere.toml", dir).exit_code == 2);
    const auto bad_shard = run_isbs("run " + test_campaign("determinism.toml") + " --shard 4/3", dir);
    CHECK(bad_shard.exit_code == 2);
    CHECK_THAT(bad_shard.err, Catch::Contains("--shard: expected K/N with 1 <= K <= N, got '4/3'"));
}

TEST_CASE("merge refuses a shard manifest that does not describe a shard of the campaign", "[shards][errors]") {
    const std::string dir = isbs::test::make_temp_dir();
    for (int k = 1; k <= 2; ++k)
        REQUIRE(run_isbs("run " + test_campaign("determinism.toml") + " --shard " + std::to_string(k) + "/2 --out s" +
                             std::to_string(k),
                         dir)
                    .exit_code == 0);
    const std::string manifest = read_text(dir + "/s2/shard.json");
    const auto edited = [&](const std::string& from, const std::string& to) {
        std::string text = manifest;
        text.replace(text.find(from), from.size(), to);
        std::ofstream(dir + "/s2/shard.json") << text;
        return run_isbs("merge s1 s2 --out m", dir);
    };
    for (const auto& [from, to, message] : std::vector<std::tuple<std::string, std::string, std::string>>{
             {"\"run_end\": 48", "\"run_end\": 49", "does not describe a shard of this campaign"},
             {"\"shard\": 2", "\"shard\": 7", "does not describe a shard of this campaign"},
             {"\"run_begin\": 24", "\"run_begin\": 24.5", "run_begin: not a whole number"}}) {
        INFO(to);
        const auto merge = edited(from, to);
        CHECK(merge.exit_code == 2);
        CHECK_THAT(merge.err, Catch::Contains("s2/shard.json") && Catch::Contains(message));
    }
    const auto empty_shard = run_isbs("run " + test_campaign("determinism.toml") + " --shard '' --out e", dir);
    CHECK(empty_shard.exit_code == 2);
    CHECK_THAT(empty_shard.err, Catch::Contains("--shard: expected K/N"));
    CHECK_FALSE(std::filesystem::exists(dir + "/e"));
}

TEST_CASE("a block run into memory holds the bits the checkpoint holds at its slots, and nothing outside them",
          "[shards][mpi]") {
    // What an MPI worker sends: the engine's records of units [begin, end) in a BlockRecords.
    const isbs::Campaign campaign = isbs::load_campaign(test_campaign("target-allocation.toml"));
    const isbs::RecordLayout layout(campaign);
    const isbs::RecordCodec codec(campaign);
    const std::string path = isbs::test::make_temp_dir() + "/checkpoint.bin";
    isbs::Checkpoint whole(path, codec, false);
    isbs::EngineOptions options;
    options.threads = 2;
    REQUIRE(isbs::run_campaign(campaign, whole, options).runs_done == campaign.runs);

    const long begin = campaign.runs / 3, end = 2 * campaign.runs / 3;
    isbs::BlockRecords block(layout, begin, end, codec.length());
    options.run_begin = begin;
    options.run_end = end;
    REQUIRE(isbs::run_campaign(campaign, block, options).runs_done == end);
    std::size_t at = 0, slots = 0;
    for (const auto& [first, count] : block.ranges()) {
        std::vector<double> expected(count * codec.length());
        whole.read_many(first, count, expected);
        const auto got = block.buffer().subspan(at, expected.size());
        CHECK(std::memcmp(got.data(), expected.data(), expected.size() * sizeof(double)) == 0);
        at += expected.size();
        slots += count;
    }
    CHECK(at == block.buffer().size());
    CHECK(slots > 0);
    std::vector<double> record(codec.length());
    CHECK_THROWS_AS(block.read(layout.slot(0, layout.runs_within(0, end), 0), record), std::out_of_range);
    CHECK_THROWS_AS(block.write(layout.slot(0, 0, 0), record), std::out_of_range);
}
