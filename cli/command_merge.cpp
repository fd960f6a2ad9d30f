// `isbs merge DIR_1 … DIR_N --out DIR`: the shards of one campaign into the outputs a
// single process would have written (byte-identical outside provenance).

#include <chrono>
#include <filesystem>
#include <memory>

#include "campaign_file.h"
#include "campaign_outputs.h"
#include "commands.h"
#include "engine.h"
#include "input_error.h"
#include "run_record.h"
#include "shard.h"

namespace isbs::cli {
namespace {

struct MergeOptions {
    std::vector<std::string> shards;
    std::string out;
    std::string campaign;
};

int run_merge(const MergeOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const std::string started_utc = utc_now();
    std::vector<std::pair<std::string, ShardManifest>> shards;
    for (const std::string& dir : options.shards) shards.emplace_back(dir, read_manifest(dir + "/shard.json"));
    const Campaign campaign = load_campaign(options.campaign.empty() ? shards.front().second.campaign_file
                                                                     : options.campaign);
    check_shard_cover(campaign, shards);

    const RecordCodec codec(campaign.inputs.size(), campaign.faults.size());
    const auto strata = static_cast<int>(campaign_strata(campaign).size());
    const std::size_t configurations = campaign.configurations.size();
    const std::size_t slots = static_cast<std::size_t>(strata) * static_cast<std::size_t>(campaign.runs) * configurations;
    std::filesystem::create_directories(options.out);
    const std::string records_path = options.out + "/records.bin";
    {
        Checkpoint merged(records_path + ".partial", campaign.file_hash, codec.length(), slots, false);
        for (const auto& [dir, manifest] : shards) {
            const Checkpoint shard(dir + "/records.bin", campaign.file_hash, codec.length(), slots, true);
            const auto runs = static_cast<std::size_t>(manifest.run_end - manifest.run_begin);
            std::vector<double> block(runs * configurations * codec.length());
            for (int s = 0; s < strata; ++s) {
                const std::size_t first = record_slot(campaign, s, manifest.run_begin, 0);
                shard.read_many(first, runs * configurations, block);
                merged.write(first, block);
            }
        }
    }
    std::filesystem::rename(records_path + ".partial", records_path);
    const Checkpoint records(records_path, campaign.file_hash, codec.length(), slots, true);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return write_campaign_outputs(options.out, campaign, records, campaign.runs,
                                  make_provenance(0, started_utc, wall_s, false));
}

}  // namespace

Command add_merge(CLI::App& app) {
    auto options = std::make_shared<MergeOptions>();
    app.add_option("shards", options->shards, "the shards' output folders (from isbs run --shard K/N)")->required();
    app.add_option("--out", options->out, "the merged output folder")->required();
    app.add_option("--campaign", options->campaign, "the campaign file (default: the one the shards name)");
    return [options] { return run_merge(*options); };
}

}  // namespace isbs::cli
