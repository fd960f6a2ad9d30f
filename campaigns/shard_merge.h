#pragma once
// `isbs merge`'s records: the finished shards of one campaign (shard.h) into the one
// records.bin a single process would have written, every shard's every record checked
// before anything is written.

#include <string>
#include <utility>
#include <vector>

#include "campaign.h"
#include "shard.h"

namespace isbs {

/// Checks that `shards` (each with the folder it came from) cover `campaign` (check_shard_cover)
/// and that every record of theirs is finished and theirs, then prepares `out`
/// (output_folder.h) and writes `out`/records.bin (through records.bin.partial, renamed
/// once whole). A shard's records.bin that is missing, damaged, truncated or another
/// shard's is an InputError naming the file and the record, with the command that
/// re-runs the shard into a new folder (a finished shard has no checkpoint to resume).
void merge_shard_records(const Campaign& campaign, const std::vector<std::pair<std::string, ShardManifest>>& shards,
                         const std::string& out);

}  // namespace isbs
