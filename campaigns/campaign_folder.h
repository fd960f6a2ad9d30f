#pragma once
// A campaign's output folder and the checkpoint its records go into, checked before
// any work starts (`isbs run`, `isbs merge`, `isbs.run_campaign`): bad input is an
// InputError naming the folder and the reason, and nothing is written then.

#include <cstdint>
#include <memory>
#include <string>

#include "campaign.h"
#include "checkpoint.h"

namespace isbs {

/// Creates `folder` (and its parents) and checks that files can be written into it;
/// InputError naming it and the reason otherwise (a file in the way, no permission).
/// Creates nothing when the check fails before the folder exists.
void prepare_output_folder(const std::string& folder);

/// Checks, before any work, that a campaign of `slots` records of `record_length`
/// doubles fits: its checkpoint on the disk that holds `folder` (less `existing_bytes`
/// already written), and — when the command computes statistics — their per-run rows
/// in this machine's memory. InputError with both sizes otherwise.
void check_campaign_fits(const std::string& folder, std::size_t slots, std::size_t record_length,
                         std::uintmax_t existing_bytes, bool statistics);

/// The checkpoint `out/checkpoint.bin` of `campaign`, created (or, with `resume`,
/// reopened) once it is known to fit and `out` to be writable. `shard`: the folder of
/// one shard (finished with shard.json, no statistics computed) rather than of the
/// whole campaign (finished with summary.json). With `resume` and no checkpoint:
/// nullptr when the folder is finished (nothing to resume), InputError otherwise.
std::unique_ptr<Checkpoint> open_campaign_checkpoint(const Campaign& campaign, const std::string& out, bool resume,
                                                     bool shard);

}  // namespace isbs
