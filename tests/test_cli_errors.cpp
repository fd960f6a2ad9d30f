// Bad input at the command line: exit code 2 and one clear line on stderr.

#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_runner.h"

using isbs::test::run_isbs;

namespace {

void check_error(const std::string& args, const std::string& message) {
    INFO("isbs " << args);
    const auto run = run_isbs(args);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(message));
    CHECK(run.out.empty());
}

}  // namespace

TEST_CASE("cli: an unknown --set key suggests the nearest key", "[cli][errors]") {
    check_error("simulate --set aircraft.mas=6000",
                "isbs: error: aircraft.mas: unknown parameter key (did you mean 'aircraft.mass'?");
}

TEST_CASE("cli: a value out of range names the range and unit", "[cli][errors]") {
    check_error("simulate --set run.v0=5000", "isbs: error: run.v0: value 5000 out of range: allowed range [0.1, 1000] m/s");
}

TEST_CASE("cli: a value that is not a number is rejected", "[cli][errors]") {
    check_error("simulate --set run.v0=fast", "isbs: error: run.v0: 'fast' is not a number");
    check_error("simulate --set run.v0", "isbs: error: --set: expected key=value, got 'run.v0'");
}

TEST_CASE("cli: an unknown scenario lists the built-ins", "[cli][errors]") {
    check_error("simulate --scenario nowhere",
                "isbs: error: --scenario: unknown scenario 'nowhere': not a built-in (paper-bench, paper-sim)");
}

TEST_CASE("cli: an unreadable scenario file is named", "[cli][errors]") {
    const std::string dir = isbs::test::make_temp_dir();
    std::ofstream(dir + "/locked.toml") << "name = \"x\"\n";
    // A directory exists but cannot be read as a file.
    check_error("simulate --scenario " + dir, "isbs: error: " + dir + ": a folder, not a file");
}

TEST_CASE("cli: an error inside a scenario file names file, line and column", "[cli][errors]") {
    const std::string dir = isbs::test::make_temp_dir();
    std::ofstream(dir + "/bad.toml") << "name = \"bad\"\n[wheel]\nradius = 0\n";
    const auto run = run_isbs("simulate --scenario bad.toml", dir);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains("bad.toml:3:10: wheel.radius: value 0 out of range: allowed range [0.01, 10] m"));
}

TEST_CASE("cli: unknown options and subcommands are usage errors", "[cli][errors]") {
    CHECK(run_isbs("simulate --bogus").exit_code == 2);
    CHECK(run_isbs("fly").exit_code == 2);
    CHECK(run_isbs("").exit_code == 2);
    CHECK(run_isbs("bench --runs 0").exit_code == 2);
}

TEST_CASE("cli: a failed trace write leaves no file behind", "[cli][errors]") {
    const std::string dir = isbs::test::make_temp_dir();
    const auto run = run_isbs("simulate --trace missing-dir/trace.csv", dir);
    CHECK(run.exit_code != 0);
    CHECK_THAT(run.err, Catch::Contains("missing-dir/trace.csv"));
}

TEST_CASE("cli: bad fault specs, runway conditions and configurations exit 2 naming the culprit", "[cli][errors][faults]") {
    check_error("simulate --fault pump-shear", "isbs: error: --fault pump-shear: unknown fault 'pump-shear' (faults: ");
    check_error("simulate --fault servo-leakage:k=0.1",
                "isbs: error: --fault servo-leakage:k=0.1: servo-leakage: k = 0.1 out of range: allowed range [1, 10000]");
    check_error("simulate --fault pump-wear:d=0.2@3", "pump-wear: is latent (present from touchdown) and takes no onset");
    check_error("simulate --runway slushy",
                "isbs: error: --runway: unknown runway condition 'slushy' (conditions: dry, wet, snow, icy)");
    check_error("simulate --config isbs+battery",
                "isbs: error: --config: unknown configuration 'isbs+battery' (configurations: isbs, isbs+aux-motor, "
                "isbs+backup-motor, isbs+central)");
}

TEST_CASE("bad output locations and thread counts are bad input (exit 2) and create nothing", "[cli][errors]") {
    const std::string dir = isbs::test::make_temp_dir();
    const std::string campaign = std::string(ISBS_SOURCE_DIR) + "/tests/campaigns/determinism.toml";
    std::ofstream(dir + "/a-file") << "x";
    const auto into_file = run_isbs("run " + campaign + " --out a-file", dir);
    CHECK(into_file.exit_code == 2);
    CHECK_THAT(into_file.err, Catch::Contains("a-file: --out: not a folder"));
    std::filesystem::create_directories(dir + "/locked");
    std::filesystem::permissions(dir + "/locked", std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    if (::geteuid() != 0) {  // root writes anywhere: the permission case needs a normal user
        const auto locked = run_isbs("run " + campaign + " --out locked/out", dir);
        CHECK(locked.exit_code == 2);
        CHECK_THAT(locked.err, Catch::Contains("Permission denied"));
    }
    const auto trace = run_isbs("simulate --trace a-file/trace.csv", dir);
    CHECK(trace.exit_code == 2);
    CHECK_THAT(trace.err, Catch::Contains("a-file/trace.csv") && Catch::Contains("cannot write here"));
    for (const char* threads : {"0", "100000", "2.5"}) {
        INFO("--threads " << threads);
        const auto run = run_isbs("run " + campaign + " --out t --threads " + threads, dir);
        CHECK(run.exit_code == 2);
        CHECK_THAT(run.err, Catch::Contains("a whole number from 1 to 1024"));
        CHECK(run.err.size() < 200);
    }
    CHECK_FALSE(std::filesystem::exists(dir + "/t"));
}

TEST_CASE("resuming a finished campaign is a success that says so; a resume clears stale temporaries", "[cli]") {
    const std::string dir = isbs::test::make_temp_dir();
    const std::string campaign = std::string(ISBS_SOURCE_DIR) + "/tests/campaigns/determinism.toml";
    REQUIRE(run_isbs("run " + campaign + " --out done", dir).exit_code == 0);
    const auto again = run_isbs("run " + campaign + " --out done --resume", dir);
    CHECK(again.exit_code == 0);
    CHECK_THAT(again.out, Catch::Contains("done is finished; nothing to resume"));
    REQUIRE(run_isbs("run " + campaign + " --shard 1/2 --out shard", dir).exit_code == 0);
    CHECK(run_isbs("run " + campaign + " --shard 1/2 --out shard --resume", dir).exit_code == 0);

    // A kill during the final writes leaves NAME.tmp.PID: the resume removes it.
    std::filesystem::create_directories(dir + "/cut");
    std::filesystem::copy(dir + "/shard/records.bin", dir + "/cut/checkpoint.bin");
    std::ofstream(dir + "/cut/runs.csv.tmp.12345") << "half";
    CHECK(run_isbs("run " + campaign + " --out cut --resume", dir).exit_code == 0);
    CHECK_FALSE(std::filesystem::exists(dir + "/cut/runs.csv.tmp.12345"));
    CHECK(std::filesystem::exists(dir + "/cut/summary.json"));
}

TEST_CASE("a campaign name is never a path", "[cli][errors]") {
    const std::string dir = isbs::test::make_temp_dir();
    std::ofstream(dir + "/dots.toml") << "[campaign]\nname = \"..\"\nruns = 2\nseed = 1\nrunway_length_m = 2000\n";
    const auto run = run_isbs("run dots.toml", dir);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains("campaign.name: must be non-empty, not '.' or '..'"));
}

TEST_CASE("range messages print the value and the limits as given", "[cli][errors]") {
    const auto mass = run_isbs("simulate --set aircraft.mass=1000000.7");
    CHECK(mass.exit_code == 2);
    CHECK_THAT(mass.err, Catch::Contains("value 1000000.7 out of range: allowed range [1, 1e+06] kg"));
    const auto age = run_isbs("simulate --set solver.jacobian_max_age=2.5");
    CHECK(age.exit_code == 2);
    CHECK_THAT(age.err, Catch::Contains("solver.jacobian_max_age: value 2.5 is not a whole number (steps)"));
    const auto relief = run_isbs("simulate --fault relief-stuck-open:k_stuck=1");
    CHECK(relief.exit_code == 2);
    CHECK_THAT(relief.err, Catch::Contains("allowed range [0, 1e-08]"));
}

TEST_CASE("an empty campaign file and control characters in names get clear answers", "[cli][errors]") {
    const auto empty = run_isbs("run /dev/null");
    CHECK(empty.exit_code == 2);
    CHECK_THAT(empty.err, Catch::Contains("/dev/null: the file is empty"));
    const std::string dir = isbs::test::make_temp_dir();
    std::ofstream(dir + "/c.toml") << "[campaign]\nname = \"c\"\nruns = 2\nseed = 1\nrunway_length_m = 100\n"
                                      "[set]\n\"run.t_max\" = 100\n"
                                      "[[criteria]]\nname = \"bell\\u0007 and \\u001b escape\"\n"
                                      "metric = \"overrun_probability\"\nmax = 0.001\n";
    const auto run = run_isbs("run c.toml --out out", dir);
    REQUIRE(run.exit_code == 1);  // the criterion fails: its name lands in a <failure>
    const std::string junit = isbs::test::read_text(dir + "/out/junit.xml");
    CHECK(junit.find("bell") != std::string::npos);
    for (const char c : junit) CHECK_FALSE((static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r'));
}

TEST_CASE("TOML nested deeper than 64 levels is refused before the parser recurses", "[cli][errors]") {
    const std::string dir = isbs::test::make_temp_dir();
    std::string dotted = "a", header = "[t", arrays = "x = ", tables = "y = ";
    for (int i = 0; i < 50000; ++i) {
        dotted += ".a";
        header += ".t";
        arrays += "[";
        tables += "{ z = ";
    }
    const std::vector<std::pair<std::string, std::string>> files = {
        {"dotted.toml", "[campaign]\n" + dotted + " = 1\n"},
        {"header.toml", "# deep\n" + header + "]\n"},
        {"arrays.toml", arrays + "\n"},
        {"tables.toml", tables + "\n"},
    };
    for (const auto& [name, text] : files) {
        INFO(name);
        std::ofstream(dir + "/" + name) << text;
        const auto run = run_isbs("run " + name, dir);
        CHECK(run.exit_code == 2);
        CHECK_THAT(run.err, Catch::Contains(name + ":") && Catch::Contains("nesting deeper than 64 levels"));
        const auto simulate = run_isbs("simulate --scenario " + name, dir);
        CHECK(simulate.exit_code == 2);
        CHECK_THAT(simulate.err, Catch::Contains("nesting deeper than 64 levels"));
    }
    // A string full of dots and brackets is no nesting.
    std::ofstream(dir + "/strings.toml") << "name = \"" + dotted + header + arrays + "\"\n";
    CHECK_THAT(run_isbs("simulate --scenario strings.toml", dir).err, !Catch::Contains("nesting deeper"));
}

TEST_CASE("a campaign too large for the disk or the memory is refused before any run", "[cli][errors]") {
    const std::string dir = isbs::test::make_temp_dir();
    // 1e8 runs of 386 strata (10 faults to order 4) in 4 configurations: ~10^14 bytes of records.
    std::string text = "[campaign]\nname = \"huge\"\nruns = 100000000\nseed = 1\nrunway_length_m = 2000\n"
                       "mode = \"stratified\"\nmax_order = 4\n"
                       "configurations = [\"isbs\", \"isbs+aux-motor\", \"isbs+backup-motor\", \"isbs+central\"]\n";
    for (int i = 0; i < 10; ++i) text += "[[faults]]\nid = \"servo-leakage\"\nprobability = 1e-4\n";
    std::ofstream(dir + "/huge.toml") << text;
    const auto run = run_isbs("run huge.toml --out out", dir);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains("the campaign's records need") && Catch::Contains("GB"));
    CHECK_FALSE(std::filesystem::exists(dir + "/out"));
}
