// Records are never trusted (issue: no wrong number, no crash): a changed, flipped,
// out-of-range or misplaced value in a shard, a merged campaign or a checkpoint is
// named — file, record, field — with exit 2 and no output, by merge, report and
// run --resume alike.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "campaign_file.h"
#include "campaign_test_support.h"

using namespace isbs;
using isbs::test::run_isbs;
using isbs::test::test_campaign;

namespace {

constexpr std::size_t kHeaderBytes = 64;

/// Overwrites double `field` of record `record` of a records file with `value`.
void overwrite(const std::string& file, std::size_t record_length, std::size_t record, std::size_t field, double value) {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(kHeaderBytes + (record * record_length + field) * sizeof(double)));
    f.write(reinterpret_cast<const char*>(&value), sizeof value);
}

/// Flips one bit of double `field` of record `record`.
void flip_bit(const std::string& file, std::size_t record_length, std::size_t record, std::size_t field, int bit) {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    const auto at = static_cast<std::streamoff>(kHeaderBytes + (record * record_length + field) * sizeof(double));
    double value = 0;
    f.seekg(at);
    f.read(reinterpret_cast<char*>(&value), sizeof value);
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    bits ^= std::uint64_t{1} << bit;
    std::memcpy(&value, &bits, sizeof bits);
    f.seekp(at);
    f.write(reinterpret_cast<const char*>(&value), sizeof value);
}

/// Where the fields of a record are (run_record.cpp's layout).
struct Layout {
    std::size_t length, run, stratum, weight, status, stop_distance, integrator_steps;
};

Layout layout_of(const Campaign& campaign) {
    const std::size_t status = 4 + campaign.inputs.size() + 6 * campaign.faults.size();
    // run, stratum, configuration, weight, inputs, faults; then status, stopped, stop_time_s, stop_distance_m
    const auto fields = result_fields();
    const auto steps = static_cast<std::size_t>(
        std::find_if(fields.begin(), fields.end(), [](const ResultField& f) { return f.name == "integrator_steps"; }) -
        fields.begin());
    return {RecordCodec(campaign).length(), 0, 1, 3, status, status + 3, status + steps};
}

}  // namespace

TEST_CASE("merge names a corrupted shard record, field by field, and writes nothing", "[integrity]") {
    const std::string dir = isbs::test::make_temp_dir();
    const std::string file = test_campaign("determinism.toml");
    const Campaign campaign = load_campaign(file);
    const Layout l = layout_of(campaign);
    REQUIRE(run_isbs("run " + file + " --shard 1/2 --out s1", dir).exit_code == 0);
    REQUIRE(run_isbs("run " + file + " --shard 2/2 --out s2", dir).exit_code == 0);
    // Record 60 of the shard file: stratum "all", run 30, configuration isbs (runs 24-47 are shard 2's).
    const std::size_t record = 60;
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    struct Damage {
        const char* what;
        std::function<void(const std::string&)> apply;
        const char* message;
    };
    const std::vector<Damage> damages = {
        {"stop distance 1e9", [&](auto& f) { overwrite(f, l.length, record, l.stop_distance, 1e9); }, "checksum"},
        {"a bit flip", [&](auto& f) { flip_bit(f, l.length, record, l.stop_distance, 3); }, "checksum"},
        {"status 77", [&](auto& f) { overwrite(f, l.length, record, l.status, 77); }, "status: a value no run produces"},
        {"stop distance NaN", [&](auto& f) { overwrite(f, l.length, record, l.stop_distance, nan); },
         "stop_distance_m: a value no run produces"},
        {"run -5", [&](auto& f) { overwrite(f, l.length, record, l.run, -5); }, "run: not a run index"},
        // The fuzzer's finding: a step count outside long's range was cast before any check (undefined behaviour).
        {"integrator steps -2.26e279", [&](auto& f) { overwrite(f, l.length, record, l.integrator_steps, -2.26125e279); },
         "integrator_steps: a value no run produces"},
        {"integrator steps NaN", [&](auto& f) { overwrite(f, l.length, record, l.integrator_steps, nan); },
         "integrator_steps: a value no run produces"},
        {"integrator steps 2.5", [&](auto& f) { overwrite(f, l.length, record, l.integrator_steps, 2.5); },
         "integrator_steps: a value no run produces"},
        {"weight NaN", [&](auto& f) { overwrite(f, l.length, record, l.weight, nan); }, "weight: not a positive finite"},
        {"mass inf", [&](auto& f) { overwrite(f, l.length, record, 4, inf); }, "input 1: not finite"},
        {"stratum 99", [&](auto& f) { overwrite(f, l.length, record, l.stratum, 99); }, "stratum: another stratum"},
        {"runway index 7", [&](auto& f) { overwrite(f, l.length, record, 4 + 2, 7); },
         "runway: outside what the campaign draws"},
        {"a truncated file", [&](auto& f) { std::filesystem::resize_file(f, kHeaderBytes + 70 * l.length * 8); },
         "damaged: it lacks run"},
        {"a damaged header", [&](auto& f) { std::fstream(f, std::ios::in | std::ios::out | std::ios::binary) << "XSBS"; },
         "not an isbs record file"},
    };
    for (const Damage& damage : damages) {
        INFO(damage.what);
        std::filesystem::remove_all(dir + "/bad");
        std::filesystem::copy(dir + "/s2", dir + "/bad");
        damage.apply(dir + "/bad/records.bin");
        const auto merge = run_isbs("merge s1 bad --out m", dir);
        CHECK(merge.exit_code == 2);
        CHECK_THAT(merge.err, Catch::Contains("bad/records.bin") && Catch::Contains(damage.message));
        CHECK_FALSE(std::filesystem::exists(dir + "/m"));
    }
}

TEST_CASE("report and run --resume refuse a corrupted record with exit 2", "[integrity]") {
    const std::string dir = isbs::test::make_temp_dir();
    const std::string file = test_campaign("stratified.toml");
    const Layout l = layout_of(load_campaign(file));
    REQUIRE(run_isbs("run " + file + " --shard 1/1 --out done", dir).exit_code == 0);
    REQUIRE(run_isbs("merge done --out m", dir).exit_code == 0);
    overwrite(dir + "/m/records.bin", l.length, 5, l.stratum, 1e6);  // a stratum index used as an index
    const auto report = run_isbs("report m", dir);
    CHECK(report.exit_code == 2);
    CHECK_THAT(report.err, Catch::Contains("m/records.bin") && Catch::Contains("stratum"));

    // An interrupted campaign's checkpoint (the same format as a shard's records), corrupted, then resumed.
    std::filesystem::create_directories(dir + "/again");
    std::filesystem::copy(dir + "/done/records.bin", dir + "/again/checkpoint.bin");
    overwrite(dir + "/again/checkpoint.bin", l.length, 7, l.status, 77);
    const auto resume = run_isbs("run " + file + " --out again --resume", dir);
    CHECK(resume.exit_code == 2);
    CHECK_THAT(resume.err, Catch::Contains("again/checkpoint.bin") && Catch::Contains("status"));
}
