#pragma once
// A campaign's output folder (output_folder.h) and the checkpoint its records go into,
// checked before any work starts (`isbs run`, `isbs merge`, `isbs.run_campaign`): bad
// input is an InputError naming the folder and the reason, and nothing is written then.

#include <cstdint>
#include <memory>
#include <string>

#include "campaign.h"
#include "checkpoint.h"
#include "output_folder.h"

namespace isbs {

/// Checks, before any work, that a campaign of `slots` records of `record_length`
/// doubles fits: its checkpoint on the disk that holds `folder` (less `existing_bytes`
/// already written), and — when the command computes statistics — their per-run rows
/// in this machine's memory. InputError with both sizes otherwise.
void check_campaign_fits(const std::string& folder, std::size_t slots, std::size_t record_length,
                         std::uintmax_t existing_bytes, bool statistics);

/// A campaign folder's checkpoint as open_campaign_checkpoint found it.
struct CampaignCheckpoint {
    std::unique_ptr<Checkpoint> checkpoint;  ///< nullptr: the folder is finished, nothing to resume
    bool started_afresh = false;             ///< --resume found no checkpoint: the campaign starts from its first run
};

/// The checkpoint `out/checkpoint.bin` of `campaign`, created (or, with `resume`,
/// reopened) once `out` is known to be a place for it (output_folder.h) and the campaign
/// to fit. `shard`: the folder of one shard (finished with shard.json, no statistics
/// computed) rather than of the whole campaign (finished with summary.json). With
/// `resume` and no checkpoint: no checkpoint when the folder is finished (nothing to
/// resume), else a fresh start under the rules of a fresh run (a requeued batch job
/// passes --resume every time, its first start included).
CampaignCheckpoint open_campaign_checkpoint(const Campaign& campaign, const std::string& out, bool resume, bool shard);

}  // namespace isbs
