#include "json_text.h"
#include "shard.h"

#include <algorithm>
#include <charconv>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "input_error.h"
#include "scenario.h"

namespace isbs {
namespace {

int parse_positive(std::string_view text, std::string_view whole) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value < 1)
        throw InputError({"", 0, "--shard"}, "expected K/N with 1 <= K <= N, got '" + std::string(whole) + "'");
    return value;
}

std::string range_text(long begin, long end) {
    return "runs " + std::to_string(begin) + "-" + std::to_string(end - 1);
}

}  // namespace

ShardSpec parse_shard(std::string_view text) {
    const auto slash = text.find('/');
    if (slash == std::string_view::npos)
        throw InputError({"", 0, "--shard"}, "expected K/N with 1 <= K <= N, got '" + std::string(text) + "'");
    ShardSpec shard{parse_positive(text.substr(0, slash), text), parse_positive(text.substr(slash + 1), text)};
    if (shard.index > shard.count)
        throw InputError({"", 0, "--shard"}, "expected K/N with 1 <= K <= N, got '" + std::string(text) + "'");
    return shard;
}

ShardManifest shard_manifest(const Campaign& campaign, ShardSpec shard) {
    const auto bound = [&](int k) { return static_cast<long>(static_cast<long long>(k) * campaign.runs / shard.count); };
    return {campaign.file, campaign.file_hash, shard, bound(shard.index - 1), bound(shard.index), std::nullopt};
}

std::string manifest_json(const ShardManifest& m) {
    nlohmann::ordered_json j{{"schema", "isbs.shard/1"},   {"campaign_file", m.campaign_file},
                             {"campaign_hash", m.campaign_hash}, {"shard", m.shard.index},
                             {"shards", m.shard.count},    {"run_begin", m.run_begin},
                             {"run_end", m.run_end}};
    if (m.wall_time_s) j["wall_time_s"] = *m.wall_time_s;
    return json_text(j);
}

ShardManifest read_manifest(const std::string& path) {
    try {
        const nlohmann::json j = nlohmann::json::parse(read_input_file(path));
        if (j.at("schema") != "isbs.shard/1") throw InputError({path, 0, "schema"}, "not an isbs shard manifest");
        for (const char* key : {"shard", "shards", "run_begin", "run_end"})
            if (!j.at(key).is_number_integer()) throw InputError({path, 0, key}, "not a whole number");
        ShardManifest m{j.at("campaign_file"), j.at("campaign_hash"), {j.at("shard"), j.at("shards")},
                        j.at("run_begin"), j.at("run_end"), std::nullopt};
        if (j.contains("wall_time_s")) m.wall_time_s = j.at("wall_time_s").get<double>();
        return m;
    } catch (const nlohmann::json::exception& error) {
        throw InputError({path, 0, ""}, std::string("not an isbs shard manifest: ") + error.what());
    }
}

ShardManifest read_shard_folder(const std::string& dir) {
    const std::string manifest = dir + "/shard.json";
    std::error_code error;
    if (!std::filesystem::exists(manifest, error) && std::filesystem::exists(dir + "/checkpoint.bin", error))
        throw InputError({dir, 0, ""}, "an unfinished shard (a checkpoint.bin and no shard.json yet): finish it with "
                                       "isbs run FILE --shard K/N --out " + dir +
                                           " --resume (FILE and K/N as it was started), then merge again");
    return read_manifest(manifest);
}

std::string shard_rerun_command(const std::string& campaign_file, const ShardManifest& m, const std::string& dir) {
    std::string folder = dir;
    while (folder.size() > 1 && folder.back() == '/') folder.pop_back();
    return "isbs run " + campaign_file + " --shard " + std::to_string(m.shard.index) + "/" +
           std::to_string(m.shard.count) + " --out " + folder + "-rerun";
}

void check_shard_cover(const Campaign& campaign, const std::vector<std::pair<std::string, ShardManifest>>& shards) {
    for (const auto& [dir, m] : shards)
        if (m.campaign_hash != campaign.file_hash)
            throw InputError({dir, 0, ""}, "a foreign shard: it belongs to campaign file " + m.campaign_file +
                                               " (hash " + m.campaign_hash + "), not " + campaign.file + " (hash " +
                                               campaign.file_hash + ")");
    for (const auto& [dir, m] : shards) {
        const bool valid_shard = m.shard.count >= 1 && m.shard.index >= 1 && m.shard.index <= m.shard.count;
        const ShardManifest expected = valid_shard ? shard_manifest(campaign, m.shard) : ShardManifest{};
        if (!valid_shard || m.run_begin != expected.run_begin || m.run_end != expected.run_end)
            throw InputError({dir + "/shard.json", 0, ""},
                             "does not describe a shard of this campaign (shard " + std::to_string(m.shard.index) +
                                 " of " + std::to_string(m.shard.count) + ", " + range_text(m.run_begin, m.run_end) +
                                 " of " + std::to_string(campaign.runs) + ")");
    }
    std::vector<std::pair<std::string, ShardManifest>> sorted = shards;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const auto& a, const auto& b) { return a.second.run_begin < b.second.run_begin; });
    long covered = 0;
    std::string previous;
    for (const auto& [dir, m] : sorted) {
        if (m.run_begin < covered)
            throw InputError({dir, 0, ""}, "a duplicate shard: its " + range_text(m.run_begin, m.run_end) +
                                               " are also in " + previous);
        if (m.run_begin > covered)
            throw InputError({"", 0, "merge"}, "a missing shard: " + range_text(covered, m.run_begin) +
                                                   " are in none of the folders given");
        covered = m.run_end;
        previous = dir;
    }
    if (covered < campaign.runs)
        throw InputError({"", 0, "merge"}, "a missing shard: " + range_text(covered, campaign.runs) +
                                               " are in none of the folders given");
}

}  // namespace isbs
