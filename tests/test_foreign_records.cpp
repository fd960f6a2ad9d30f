// A record counts only where its campaign wrote it (issue 22, item 4): a record of the
// same campaign file with another seed, copied into the same slot of a shard or a
// checkpoint, or a record moved to another slot, is refused with exit 2 naming the
// file and the record. And merge's advice for a finished shard with damaged records is
// one that works (item 8): re-run it into a new folder, for --resume has nothing to do.

#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>

#include "campaign_file.h"
#include "campaign_test_support.h"
#include "configurations.h"
#include "engine.h"
#include "record_codec.h"
#include "record_layout.h"
#include "strata.h"

using namespace isbs;
using isbs::test::read_text;
using isbs::test::run_isbs;
using isbs::test::test_campaign;

namespace {

constexpr std::size_t kHeaderBytes = 64;

/// A records file's slot length in bytes (its header's record length, in doubles).
std::size_t slot_bytes(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    in.seekg(24);
    unsigned char bytes[8] = {};
    in.read(reinterpret_cast<char*>(bytes), sizeof bytes);
    std::uint64_t length = 0;
    for (int i = 7; i >= 0; --i) length = (length << 8) | bytes[i];
    return static_cast<std::size_t>(length) * sizeof(double);
}

std::string read_slot(const std::string& file, std::size_t slot) {
    const std::size_t length = slot_bytes(file);
    std::string bytes(length, '\0');
    std::ifstream in(file, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(kHeaderBytes + slot * length));
    in.read(bytes.data(), static_cast<std::streamsize>(length));
    return bytes;
}

void write_slot(const std::string& file, std::size_t slot, const std::string& bytes) {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(kHeaderBytes + slot * bytes.size()));
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// How messages name the record at `slot` of `campaign`: "(stratum S, run R, configuration C)".
std::string record_name(const Campaign& campaign, std::size_t slot) {
    const RecordLayout layout(campaign);
    const auto [stratum, run] = layout.item_position(slot / layout.configurations());
    const Configuration configuration = campaign.configurations[slot % layout.configurations()];
    return "(stratum " + campaign_strata(campaign)[static_cast<std::size_t>(stratum)].label + ", run " +
           std::to_string(run) + ", configuration " + std::string(configuration_info(configuration).id) + ")";
}

/// tests/campaigns/stratified.toml with `seed = 4` (its own is 3), written into `dir`.
std::string stratified_with_seed_4(const std::string& dir) {
    const std::string own = read_text(test_campaign("stratified.toml"));
    REQUIRE(own.find("seed = 3\n") != std::string::npos);
    const std::string path = dir + "/stratified-seed-4.toml";
    std::ofstream(path) << std::regex_replace(own, std::regex("seed = 3\n"), "seed = 4\n");
    return path;
}

/// Slot 103 of the audit's reproduction, and the same slot of the campaign with seed 4.
constexpr std::size_t kSlot = 103;

/// Runs stratified.toml as one shard into `dir`/own and the same file with seed 4 into
/// `dir`/other; returns the seed-4 record of slot kSlot (not own's: the seeds differ there).
std::string foreign_record(const std::string& dir) {
    REQUIRE(run_isbs("run " + test_campaign("stratified.toml") + " --shard 1/1 --out own", dir).exit_code == 0);
    REQUIRE(run_isbs("run " + stratified_with_seed_4(dir) + " --shard 1/1 --out other", dir).exit_code == 0);
    const std::string foreign = read_slot(dir + "/other/records.bin", kSlot);
    REQUIRE(foreign.size() == 400);
    REQUIRE(foreign != read_slot(dir + "/own/records.bin", kSlot));
    return foreign;
}

/// Checks that `run` exited 2 naming `file` and the record at `slot` of stratified.toml
/// as another campaign's or slot's.
void check_refused_as_foreign(const isbs::test::CliRun& run, const std::string& file, std::size_t slot) {
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(file) &&
                            Catch::Contains(record_name(load_campaign(test_campaign("stratified.toml")), slot)) &&
                            Catch::Contains("another campaign or slot"));
}

}  // namespace

TEST_CASE("a record's seal holds for its campaign at its slot only", "[integrity][foreign]") {
    // What the CLI cases cannot reach alone: a record moved is also refused by its fields.
    const Campaign own = load_campaign(test_campaign("stratified.toml"));
    const RecordCodec codec(own);
    const auto [stratum, run] = codec.layout().item_position(kSlot / codec.layout().configurations());
    const auto configuration = static_cast<int>(kSlot % codec.layout().configurations());
    std::vector<double> slot(codec.length());
    codec.encode(replay_run(own, stratum, run, configuration), slot);
    CHECK(codec.sealed_for(slot, kSlot));
    CHECK_FALSE(codec.sealed_for(slot, kSlot - 2));
    CHECK_FALSE(RecordCodec(load_campaign(stratified_with_seed_4(isbs::test::make_temp_dir()))).sealed_for(slot, kSlot));
}

TEST_CASE("merge refuses a record of the campaign with another seed copied into the same slot of a shard",
          "[integrity][foreign]") {
    const std::string dir = isbs::test::make_temp_dir();
    write_slot(dir + "/own/records.bin", kSlot, foreign_record(dir));

    check_refused_as_foreign(run_isbs("merge own --out m", dir), "own/records.bin", kSlot);
    CHECK_FALSE(std::filesystem::exists(dir + "/m"));
}

TEST_CASE("run --resume refuses a record of the campaign with another seed copied into the same slot of a checkpoint",
          "[integrity][foreign][resume]") {
    const std::string dir = isbs::test::make_temp_dir();
    const std::string file = test_campaign("stratified.toml");
    const std::string foreign = foreign_record(dir);
    std::filesystem::create_directories(dir + "/again");
    std::filesystem::copy(dir + "/own/records.bin", dir + "/again/checkpoint.bin");
    write_slot(dir + "/again/checkpoint.bin", kSlot, foreign);

    check_refused_as_foreign(run_isbs("run " + file + " --out again --resume", dir), "again/checkpoint.bin", kSlot);
    CHECK_FALSE(std::filesystem::exists(dir + "/again/summary.json"));
}

TEST_CASE("merge refuses the campaign with another seed's whole records.bin under this campaign's header",
          "[integrity][foreign]") {
    // The header's campaign hash is no longer the only thing that binds records to a campaign.
    const std::string dir = isbs::test::make_temp_dir();
    foreign_record(dir);
    std::string records = read_text(dir + "/own/records.bin");
    records.replace(kHeaderBytes, std::string::npos, read_text(dir + "/other/records.bin").substr(kHeaderBytes));
    std::ofstream(dir + "/own/records.bin", std::ios::binary) << records;

    check_refused_as_foreign(run_isbs("merge own --out m", dir), "own/records.bin", 0);
}

TEST_CASE("merge refuses a record moved to another slot of its own file", "[integrity][foreign]") {
    const std::string dir = isbs::test::make_temp_dir();
    const std::string file = test_campaign("stratified.toml");
    REQUIRE(run_isbs("run " + file + " --shard 1/1 --out own", dir).exit_code == 0);
    const std::string records = dir + "/own/records.bin";
    const std::size_t to = kSlot - 2;  // the same stratum and configuration, the run before
    write_slot(records, to, read_slot(records, kSlot));

    const auto merge = run_isbs("merge own --out m", dir);
    CHECK(merge.exit_code == 2);
    CHECK_THAT(merge.err, Catch::Contains("own/records.bin") && Catch::Contains(record_name(load_campaign(file), to)));
    CHECK_FALSE(std::filesystem::exists(dir + "/m"));
}

TEST_CASE("a records file of an older format is refused: written by an older isbs, re-run", "[integrity][foreign]") {
    const std::string dir = isbs::test::make_temp_dir();
    const std::string file = test_campaign("stratified.toml");
    REQUIRE(run_isbs("run " + file + " --shard 1/1 --out own", dir).exit_code == 0);
    std::fstream(dir + "/own/records.bin", std::ios::in | std::ios::out | std::ios::binary) << "ISBSCKP2";

    const auto merge = run_isbs("merge own --out m", dir);
    CHECK(merge.exit_code == 2);
    CHECK_THAT(merge.err, Catch::Contains("own/records.bin") && Catch::Contains("written by an older isbs") &&
                              Catch::Contains("re-run"));
}

TEST_CASE("merge tells a finished shard with damaged records (re-run it into a new folder) from an unfinished one "
          "(resume it), and both pieces of advice work",
          "[shards][merge][resume]") {
    const std::string dir = isbs::test::make_temp_dir();
    const std::string file = test_campaign("determinism.toml");
    REQUIRE(run_isbs("run " + file + " --shard 1/2 --out s1", dir).exit_code == 0);
    REQUIRE(run_isbs("run " + file + " --shard 2/2 --out s2", dir).exit_code == 0);
    const std::string records = dir + "/bad/records.bin";
    const std::size_t length = slot_bytes(dir + "/s2/records.bin");
    // Record 60: run 30, configuration isbs (runs 24-47 are shard 2's).
    struct Damage {
        const char* what;
        std::function<void()> apply;
    };
    const std::vector<Damage> damages = {
        {"a damaged end-of-record marker",
         [&] {
             std::string slot = read_slot(records, 60);
             slot[length - 1] = static_cast<char>(slot[length - 1] ^ 0x10);
             write_slot(records, 60, slot);
         }},
        {"a truncated records.bin", [&] { std::filesystem::resize_file(records, kHeaderBytes + 70 * length); }},
        {"shard 1's records.bin in shard 2's folder",
         [&] { std::filesystem::copy_file(dir + "/s1/records.bin", records, std::filesystem::copy_options::overwrite_existing); }},
    };
    const std::string rerun = "isbs run " + file + " --shard 2/2 --out bad-rerun";
    for (const Damage& damage : damages) {
        INFO(damage.what);
        std::filesystem::remove_all(dir + "/bad");
        std::filesystem::copy(dir + "/s2", dir + "/bad");
        damage.apply();
        const auto merge = run_isbs("merge s1 bad --out m", dir);
        CHECK(merge.exit_code == 2);
        CHECK_THAT(merge.err, Catch::Contains("bad/records.bin: damaged") &&
                                  Catch::Contains("the shard is finished, so --resume has nothing to do") &&
                                  Catch::Contains(rerun));
        CHECK_FALSE(std::filesystem::exists(dir + "/m"));
    }
    // The advice works: the shard re-run into a new folder merges.
    REQUIRE(run_isbs(rerun.substr(std::string("isbs ").size()), dir).exit_code == 0);
    CHECK(run_isbs("merge s1 bad-rerun --out m", dir).exit_code == 0);

    // An unfinished shard (interrupted: a checkpoint, no shard.json) is told to resume, and that works.
    std::filesystem::create_directories(dir + "/half");
    std::filesystem::copy_file(dir + "/s2/records.bin", dir + "/half/checkpoint.bin");
    std::filesystem::resize_file(dir + "/half/checkpoint.bin", kHeaderBytes + 70 * length);
    const auto unfinished = run_isbs("merge s1 half --out m2", dir);
    CHECK(unfinished.exit_code == 2);
    CHECK_THAT(unfinished.err, Catch::Contains("half: an unfinished shard") &&
                                   Catch::Contains("--shard K/N --out half --resume"));
    REQUIRE(run_isbs("run " + file + " --shard 2/2 --out half --resume", dir).exit_code == 0);
    CHECK(run_isbs("merge s1 half --out m2", dir).exit_code == 0);
    CHECK(read_text(dir + "/m2/runs.csv") == read_text(dir + "/m/runs.csv"));
}
