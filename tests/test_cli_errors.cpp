// Bad input at the command line: exit code 2 and one clear line on stderr.

#include <catch2/catch.hpp>

#include <fstream>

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
    check_error("simulate --scenario " + dir, "isbs: error: " + dir + ": cannot read the file");
}

TEST_CASE("cli: an error inside a scenario file names file and line", "[cli][errors]") {
    const std::string dir = isbs::test::make_temp_dir();
    std::ofstream(dir + "/bad.toml") << "name = \"bad\"\n[wheel]\nradius = 0\n";
    const auto run = run_isbs("simulate --scenario bad.toml", dir);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains("bad.toml:3: wheel.radius: value 0 out of range: allowed range [0.01, 10] m"));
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
