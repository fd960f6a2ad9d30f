#include "provenance.h"

#include <unistd.h>

#include <ctime>

namespace isbs {

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return text;
}

namespace {

std::string host_name() {
    char name[256] = {};
    return ::gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string("unknown");
}

}  // namespace

Provenance make_provenance(const std::string& version, const std::string& git_commit, int threads,
                           const std::string& started_utc, double wall_time_s, bool stopped_early) {
    return {version, git_commit, "g++ " __VERSION__, host_name(), started_utc, threads, wall_time_s, stopped_early, 0,
            std::nullopt};
}

Provenance summary_provenance(const nlohmann::json& p) {
    Provenance provenance{p["version"], p["git_commit"], p["compiler"], p["host"], p["started_utc"],
                          p["threads"].get<int>(), p["wall_time_s"].get<double>(), p["stopped_early"].get<bool>(),
                          p.value("shards", 0), std::nullopt};
    if (p.contains("shards_wall_time_s") && p["shards_wall_time_s"].is_number())
        provenance.shards_wall_time_s = p["shards_wall_time_s"].get<double>();
    return provenance;
}

}  // namespace isbs
