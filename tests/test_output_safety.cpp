// Where isbs writes and what it leaves: never through a symbolic link, never into a
// folder of someone else's files, never on a pseudo file system, a bad name or path is
// bad input (exit 2) before the first landing, and no command leaves litter behind.
// The reproductions of issue 22's items 6, 7, 10, 11 and 13, as the audit gave them.

#include <catch2/catch.hpp>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "campaign_test_support.h"
#include "json_text.h"
#include "text.h"

using isbs::test::read_text;
using isbs::test::run_isbs;
using isbs::test::test_campaign;

namespace fs = std::filesystem;

namespace {

const std::string kVictimBytes = "the victim's own bytes\n";

/// A file outside every output folder that a followed link would overwrite.
std::string plant_victim(const std::string& path) {
    std::ofstream(path) << kVictimBytes;
    return path;
}

bool is_link(const std::string& path) { return fs::is_symlink(fs::symlink_status(path)); }

/// The names in `folder`, sorted.
std::vector<std::string> entries(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// TMPDIR set to `path` for the commands run while it lives.
class ScopedTmpdir {
public:
    explicit ScopedTmpdir(const std::string& path) {
        if (const char* old = std::getenv("TMPDIR")) old_ = old;
        ::setenv("TMPDIR", path.c_str(), 1);
    }
    ~ScopedTmpdir() {
        if (old_) ::setenv("TMPDIR", old_->c_str(), 1);
        else ::unsetenv("TMPDIR");
    }
    ScopedTmpdir(const ScopedTmpdir&) = delete;
    ScopedTmpdir& operator=(const ScopedTmpdir&) = delete;

private:
    std::optional<std::string> old_;
};

/// Two finished shards of determinism.toml in DIR/s1 and DIR/s2.
void run_two_shards(const std::string& dir) {
    for (const char* k : {"1", "2"})
        REQUIRE(run_isbs("run " + test_campaign("determinism.toml") + " --shard " + k + "/2 --out s" + k, dir).exit_code ==
                0);
}

}  // namespace

TEST_CASE("a symbolic link planted as checkpoint.bin is replaced, never followed", "[cli][output-safety]") {
    const std::string dir = isbs::test::make_temp_dir();
    const std::string victim = plant_victim(dir + "/victim");
    fs::create_directories(dir + "/out");
    // Every name a campaign folder holds, each a link to the victim.
    for (const char* name : {"checkpoint.bin", "records.bin", "runs.csv", "summary.json", "report.html", "junit.xml",
                             "cutsets.csv", "fault_trees.xml"})
        fs::create_symlink(victim, dir + "/out/" + name);
    const auto run = run_isbs("run " + test_campaign("determinism.toml") + " --out out", dir);
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    CHECK(read_text(victim) == kVictimBytes);
    for (const std::string& name : entries(dir + "/out")) {
        INFO(name);
        CHECK_FALSE(is_link(dir + "/out/" + name));
    }
    CHECK(read_text(dir + "/out/records.bin").substr(0, 8) == "ISBSCKP3");

    SECTION("so is one planted as the trace of a landing") {
        fs::create_symlink(victim, dir + "/trace.csv");
        REQUIRE(run_isbs("simulate --trace trace.csv", dir).exit_code == 0);
        CHECK(read_text(victim) == kVictimBytes);
        CHECK_FALSE(is_link(dir + "/trace.csv"));
    }
    SECTION("and under --resume a linked checkpoint is refused, its target untouched") {
        fs::create_directories(dir + "/again");
        fs::create_symlink(victim, dir + "/again/checkpoint.bin");
        const auto resume = run_isbs("run " + test_campaign("determinism.toml") + " --out again --resume", dir);
        CHECK(resume.exit_code == 2);
        CHECK_THAT(resume.err, Catch::Contains("again/checkpoint.bin") && Catch::Contains("symbolic link"));
        CHECK(read_text(victim) == kVictimBytes);
    }
}

TEST_CASE("an output folder that is a symbolic link is refused, its resolved path is not", "[cli][output-safety]") {
    const std::string dir = isbs::test::make_temp_dir();
    fs::create_directories(dir + "/elsewhere");
    fs::create_symlink(dir + "/elsewhere", dir + "/link");
    for (const char* out : {"link", "link/"}) {
        INFO("--out " << out);
        const auto run = run_isbs("run " + test_campaign("determinism.toml") + " --out " + out, dir);
        CHECK(run.exit_code == 2);
        CHECK_THAT(run.err, Catch::Contains(std::string(out) + ": --out: a symbolic link") &&
                                Catch::Contains("--out " + fs::canonical(dir + "/elsewhere").string()));
        CHECK(entries(dir + "/elsewhere").empty());
    }
    run_two_shards(dir);
    CHECK(run_isbs("merge s1 s2 --out link", dir).exit_code == 2);
    CHECK(entries(dir + "/elsewhere").empty());
    REQUIRE(run_isbs("run " + test_campaign("determinism.toml") + " --out elsewhere", dir).exit_code == 0);
    fs::remove(dir + "/elsewhere/report.html");
    const auto report = run_isbs("report link", dir);
    CHECK(report.exit_code == 2);
    CHECK_THAT(report.err, Catch::Contains("a symbolic link"));
    CHECK_FALSE(fs::exists(dir + "/elsewhere/report.html"));
}

TEST_CASE("an existing folder that holds files isbs did not write is refused", "[cli][output-safety]") {
    const std::string dir = isbs::test::make_temp_dir();
    fs::create_directories(dir + "/mine");
    std::ofstream(dir + "/mine/notes.txt") << "not isbs's";
    const auto run = run_isbs("run " + test_campaign("determinism.toml") + " --out mine", dir);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains("mine: --out: holds files isbs did not write (notes.txt)"));
    run_two_shards(dir);
    CHECK(run_isbs("merge s1 s2 --out mine", dir).exit_code == 2);
    CHECK(entries(dir + "/mine") == std::vector<std::string>{"notes.txt"});

    SECTION("a folder isbs wrote takes a re-run, and a default folder its own shards' folders") {
        REQUIRE(run_isbs("run " + test_campaign("determinism.toml") + " --out again", dir).exit_code == 0);
        CHECK(run_isbs("run " + test_campaign("determinism.toml") + " --out again", dir).exit_code == 0);
        for (const char* k : {"1", "2"})
            REQUIRE(run_isbs("run " + test_campaign("determinism.toml") + " --shard " + k + "/2", dir).exit_code == 0);
        const auto merge = run_isbs("merge out/determinism/shard-1-of-2 out/determinism/shard-2-of-2 --out out/determinism", dir);
        INFO(merge.err);
        CHECK(merge.exit_code == 0);
    }
}

TEST_CASE("a campaign name is a safe folder name: a NUL is refused with the allowed characters", "[cli][output-safety]") {
    const std::string dir = isbs::test::make_temp_dir();
    std::ofstream(dir + "/nul.toml") << "[campaign]\nname = \"x\\u0000y\"\nruns = 2\nseed = 1\nrunway_length_m = 2000\n";
    const auto run = run_isbs("run nul.toml", dir);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains("nul.toml:2") && Catch::Contains("campaign.name: ") &&
                            Catch::Contains("letters A-Z a-z, digits 0-9, '-', '_' and '.'"));
    CHECK_FALSE(fs::exists(dir + "/out"));
}

TEST_CASE("a campaign file whose name is not UTF-8 is refused before the first landing", "[cli][output-safety]") {
    const std::string dir = isbs::test::make_temp_dir();
    fs::copy(test_campaign("determinism.toml"), dir + "/\xff.toml");
    for (const char* command : {"run '\xff.toml' --out out", "run '\xff.toml' --out out --resume", "plan '\xff.toml' --json"}) {
        INFO(command);
        const auto run = run_isbs(command, dir);
        CHECK(run.exit_code == 2);
        CHECK_THAT(run.err, Catch::Contains("\xff.toml: not valid UTF-8"));
        CHECK_FALSE(fs::exists(dir + "/out"));
    }
}

TEST_CASE("UTF-8 is checked to RFC 3629, and JSON is written whatever the bytes", "[output-safety]") {
    for (const char* good : {"", "plain", "L\xc3\xa4nge", "\xe2\x82\xac", "\xf0\x9f\x9b\xac", "\xef\xbf\xbd", "\xf4\x8f\xbf\xbf"}) {
        INFO(good);
        CHECK(isbs::is_valid_utf8(good));
    }
    // A stray byte, a cut sequence, overlong forms, a surrogate, past U+10FFFF.
    for (const char* bad : {"\xff.toml", "\xc3", "\xe2\x82", "\xc0\xaf", "\xe0\x80\xaf", "\xf0\x80\x80\xaf",
                            "\xed\xa0\x80", "\xf4\x90\x80\x80", "\x80"}) {
        INFO(bad);
        CHECK_FALSE(isbs::is_valid_utf8(bad));
    }
    CHECK(isbs::json_text({{"host", "a\xff" "b"}}) == "{\n  \"host\": \"a\xef\xbf\xbd" "b\"\n}\n");
}

TEST_CASE("a folder on a pseudo file system, an overlong name and a folder in the way are bad paths (exit 2)", "[cli][output-safety]") {
    const std::string dir = isbs::test::make_temp_dir();
    for (const char* out : {"/proc/isbs", "/sys/isbs", "/proc"}) {
        INFO("--out " << out);
        const auto run = run_isbs("run " + test_campaign("determinism.toml") + " --out " + out, dir);
        CHECK(run.exit_code == 2);
        CHECK_THAT(run.err, Catch::Contains(std::string(out) + ": --out: on a pseudo file system") &&
                                Catch::Contains("not a place for files"));
    }
    std::ofstream(dir + "/a-file") << "x";
    fs::create_symlink("loop", dir + "/loop");
    const std::string long_name(300, 'a');
    for (const auto& [out, reason] : std::vector<std::pair<std::string, std::string>>{
             {long_name, "File name too long"}, {"x/" + long_name + "/y", "File name too long"},
             {"a-file/out", "Not a directory"}, {"loop/out", "Too many levels of symbolic links"}}) {
        INFO("--out " << out);
        const auto run = run_isbs("run " + test_campaign("determinism.toml") + " --out " + out, dir);
        CHECK(run.exit_code == 2);
        CHECK_THAT(run.err, Catch::Contains("--out: ") && Catch::Contains(reason));
        CHECK(run.err.find("GB") == std::string::npos);
    }
    CHECK(entries(dir) == std::vector<std::string>{"a-file", "loop"});
    fs::create_directories(dir + "/a-folder");
    const auto trace = run_isbs("simulate --trace a-folder", dir);
    CHECK(trace.exit_code == 2);
    CHECK_THAT(trace.err, Catch::Contains("a-folder: cannot write here: Is a directory"));
}

TEST_CASE("an interrupted isbs plan exits 130 and leaves no timing sample in TMPDIR", "[cli][output-safety]") {
    const std::string dir = isbs::test::make_temp_dir();
    fs::create_directories(dir + "/tmp");
    // Terminate the plan while its timing sample runs: once it holds the sample's file open.
    const ScopedTmpdir tmpdir(dir + "/tmp");
    const std::string sample_open = "ls -l /proc/$pid/fd 2>/dev/null | grep -q isbs-plan-";
    const auto plan = run_isbs("plan " + test_campaign("interruptible.toml") + " --threads 1 >/dev/null 2>" + dir +
                                   "/plan.err & pid=$!; " +
                                   "for i in $(seq 3000); do " + sample_open + " && break; sleep 0.001; done; " +
                                   "kill -TERM $pid; wait $pid",
                               dir);
    CHECK(plan.exit_code == 130);
    CHECK_THAT(isbs::test::read_text(dir + "/plan.err"), Catch::Contains("interrupted during the timing sample"));
    CHECK(entries(dir + "/tmp").empty());
}

TEST_CASE("a fresh run, report or merge removes the temporaries a killed isbs left", "[cli][output-safety]") {
    const std::string dir = isbs::test::make_temp_dir();
    const std::string victim = plant_victim(dir + "/victim");
    const auto plant = [&](const std::string& folder) {
        fs::create_directories(folder);
        std::ofstream(folder + "/runs.csv.tmp.12345") << "half";
        std::ofstream(folder + "/report.html.tmp.999") << "half";
        fs::create_symlink(victim, folder + "/records.bin.partial");
    };
    const auto check_clean = [&](const std::string& folder) {
        CHECK_FALSE(fs::exists(fs::symlink_status(folder + "/runs.csv.tmp.12345")));
        CHECK_FALSE(fs::exists(fs::symlink_status(folder + "/report.html.tmp.999")));
        CHECK_FALSE(fs::exists(fs::symlink_status(folder + "/records.bin.partial")));
        CHECK(read_text(victim) == kVictimBytes);
    };
    plant(dir + "/out");
    REQUIRE(run_isbs("run " + test_campaign("determinism.toml") + " --out out", dir).exit_code == 0);
    check_clean(dir + "/out");
    plant(dir + "/out");
    REQUIRE(run_isbs("report out", dir).exit_code == 0);
    check_clean(dir + "/out");
    run_two_shards(dir);
    plant(dir + "/merged");
    REQUIRE(run_isbs("merge s1 s2 --out merged", dir).exit_code == 0);
    check_clean(dir + "/merged");
}

TEST_CASE("a resume without a checkpoint starts the campaign afresh and says so", "[cli][output-safety]") {
    const std::string dir = isbs::test::make_temp_dir();
    REQUIRE(run_isbs("run " + test_campaign("determinism.toml") + " --out whole", dir).exit_code == 0);
    fs::create_directories(dir + "/empty");
    for (const char* out : {"missing", "empty"}) {
        INFO("--out " << out);
        const auto run = run_isbs("run " + test_campaign("determinism.toml") + " --out " + out + " --resume", dir);
        CHECK(run.exit_code == 0);
        CHECK_THAT(run.err, Catch::Contains(std::string("no checkpoint in ") + out + ": starting the campaign afresh"));
        CHECK(read_text(dir + "/" + out + "/runs.csv") == read_text(dir + "/whole/runs.csv"));
    }
    const auto finished = run_isbs("run " + test_campaign("determinism.toml") + " --out whole --resume", dir);
    CHECK(finished.exit_code == 0);
    CHECK_THAT(finished.out, Catch::Contains("whole is finished; nothing to resume"));
}
