#pragma once
// The outputs of a finished campaign (from one process or merged shards):
// runs.csv, summary.json, junit.xml and report.html, each whole or not at all, and
// the summary on stdout. Returns the exit code: 0 when every criterion holds, else 1.

#include <string>

#include "campaign.h"
#include "checkpoint.h"
#include "summary_json.h"

namespace isbs::cli {

/// The current time as ISO 8601 UTC.
std::string utc_now();

/// This build, this host, and the given run facts.
Provenance make_provenance(int threads, const std::string& started_utc, double wall_time_s, bool stopped_early);

int write_campaign_outputs(const std::string& out, const Campaign& campaign, const Checkpoint& records, long runs_done,
                           const Provenance& provenance);

}  // namespace isbs::cli
