#pragma once
// Shards for batch schedulers: `isbs run FILE --shard K/N` does only shard K's runs,
// the contiguous range [⌊(K−1)·runs/N⌋, ⌊K·runs/N⌋) of every stratum and
// configuration (K from 1 to N, as Slurm array indices usually are), and records in
// shard.json which runs it holds; `isbs merge` checks that shards of one campaign
// cover every run exactly once.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "campaign.h"

namespace isbs {

struct ShardSpec {
    int index = 1;  ///< K, 1 … N
    int count = 1;  ///< N
};

/// Parses "K/N"; InputError (key --shard) otherwise.
ShardSpec parse_shard(std::string_view text);

struct ShardManifest {
    std::string campaign_file;
    std::string campaign_hash;
    ShardSpec shard;
    long run_begin = 0, run_end = 0;   ///< runs [run_begin, run_end) of every stratum and configuration
    /// The wall time of the run that finished the shard (a resumed one's last attempt);
    /// absent in manifests written before it was recorded.
    std::optional<double> wall_time_s;
};

ShardManifest shard_manifest(const Campaign& campaign, ShardSpec shard);

/// shard.json text, and its reading back (InputError naming the file when it is not one).
std::string manifest_json(const ShardManifest& manifest);
ShardManifest read_manifest(const std::string& path);

/// The manifest of the shard in folder `dir`. A folder with a checkpoint and no
/// shard.json is an unfinished shard: InputError saying so and that `--resume` finishes
/// it (a shard writes shard.json last, once its records are complete).
ShardManifest read_shard_folder(const std::string& dir);

/// The command that re-runs shard `m` of `campaign_file` from its start into a new
/// folder beside `dir` (what a finished shard with damaged records needs: it has no
/// checkpoint left, so `--resume` has nothing to do).
std::string shard_rerun_command(const std::string& campaign_file, const ShardManifest& m, const std::string& dir);

/// Checks that the shards (with the folders they came from) belong to `campaign` and
/// cover runs [0, campaign.runs) exactly once; InputError naming the foreign,
/// duplicated or missing ones otherwise.
void check_shard_cover(const Campaign& campaign, const std::vector<std::pair<std::string, ShardManifest>>& shards);

}  // namespace isbs
