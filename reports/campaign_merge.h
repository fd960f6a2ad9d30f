#pragma once
// `isbs merge`'s whole job: the finished shards of one campaign into the outputs a
// single process would have written (byte-identical outside provenance), through the
// same writer as a run (campaign_files.h).

#include <string>
#include <vector>

#include "campaign_run.h"
#include "campaign_files.h"

namespace isbs {

/// Reads the shards' folders (read_shard_folder), loads their campaign (`campaign_file`,
/// or "" for the one the shards name), merges their records into `out`/records.bin
/// (merge_shard_records) and writes every output there. The provenance counts the
/// shards and adds their wall times up when each manifest records one. Returns the
/// campaign with the statistics the outputs show.
WrittenCampaign merge_campaign_shards(const std::vector<std::string>& shard_folders, const std::string& out,
                                         const std::string& campaign_file, const BuildInfo& build);

}  // namespace isbs
