#pragma once
// summary.json (schema "isbs.summary/1", documented in reports/README.md): the
// campaign, its provenance (everything that may differ between two runs of the same
// campaign, and nothing else), per-configuration statistics, paired comparisons
// and the criteria.

#include <ostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "campaign_statistics.h"

namespace isbs {

struct Provenance {
    std::string version, git_commit, compiler, host, started_utc;
    int threads = 1;
    double wall_time_s = 0;       ///< of this process (a merge: of the merge alone)
    bool stopped_early = false;   ///< a stopping rule ended the campaign before campaign.runs
    int shards = 0;               ///< merged from this many shards (0: run in one process)
    /// A merge: the shards' wall times added up, when every manifest records one.
    std::optional<double> shards_wall_time_s;
};

nlohmann::ordered_json summary_json(const Campaign& campaign, const CampaignStatistics& statistics,
                                    const Provenance& provenance);

}  // namespace isbs
