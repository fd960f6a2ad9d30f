#include "campaign_merge.h"

#include <chrono>
#include <memory>
#include <utility>

#include "campaign_file.h"
#include "campaign_files.h"
#include "checkpoint.h"
#include "provenance.h"
#include "record_codec.h"
#include "shard.h"
#include "shard_merge.h"

namespace isbs {

WrittenCampaign merge_campaign_shards(const std::vector<std::string>& shard_folders, const std::string& out,
                                         const std::string& campaign_file, const BuildInfo& build) {
    const auto start = std::chrono::steady_clock::now();
    const std::string started_utc = utc_now();
    std::vector<std::pair<std::string, ShardManifest>> shards;
    for (const std::string& dir : shard_folders) shards.emplace_back(dir, read_shard_folder(dir));
    auto loaded = std::make_unique<const Campaign>(
        load_campaign(campaign_file.empty() ? shards.front().second.campaign_file : campaign_file));
    const Campaign& campaign = *loaded;
    require_recorded_runs(campaign, "isbs merge");
    merge_shard_records(campaign, shards, out);
    const Checkpoint records(out + "/records.bin", RecordCodec(campaign), true);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Provenance provenance = make_provenance(build.version, build.git_commit, 0, started_utc, wall_s, false);
    provenance.shards = static_cast<int>(shards.size());
    provenance.shards_wall_time_s = 0.0;
    for (const auto& [dir, manifest] : shards)
        provenance.shards_wall_time_s = provenance.shards_wall_time_s && manifest.wall_time_s
                                            ? std::optional(*provenance.shards_wall_time_s + *manifest.wall_time_s)
                                            : std::nullopt;
    CampaignStatistics statistics = write_campaign_files(out, campaign, records, campaign.runs, provenance);
    return {std::move(loaded), std::move(statistics)};
}

}  // namespace isbs
