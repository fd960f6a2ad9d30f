#pragma once
// The files of a finished campaign (from one process, merged shards or `isbs report`),
// all written here, each whole or not at all: runs.csv, summary.json, report.html,
// junit.xml, cutsets.csv and fault_trees.xml. The records are decoded once, into the
// rows every writer uses (runs.csv is written in that same pass).

#include <memory>
#include <string>
#include <vector>

#include "campaign.h"
#include "campaign_statistics.h"
#include "record_store.h"
#include "subset_campaign.h"
#include "summary_json.h"

namespace isbs {

/// A campaign its outputs' writer loaded itself (`isbs merge`, `isbs report`), with the
/// statistics the outputs show (their criteria point into it, so it lives on the heap).
struct WrittenCampaign {
    std::unique_ptr<const Campaign> campaign;
    CampaignStatistics statistics;
};

/// Every file into `out` from the first `runs_done` progress units of `records`;
/// returns the statistics they show.
CampaignStatistics write_campaign_files(const std::string& out, const Campaign& campaign, const RecordStore& records,
                                        long runs_done, const Provenance& provenance);

/// The files the records and the provenance make without runs.csv and summary.json
/// (`isbs report`: report.html, junit.xml, cutsets.csv, fault_trees.xml); returns the
/// statistics they show.
CampaignStatistics write_report_files(const std::string& out, const Campaign& campaign, const RecordStore& records,
                                      long runs_done, const Provenance& provenance);

/// A subset campaign's files (summary.json, report.html, junit.xml) into `out` from its
/// outcomes; returns the statistics they show.
CampaignStatistics write_subset_campaign_files(const std::string& out, const Campaign& campaign,
                                               const std::vector<SubsetOutcome>& outcomes, const Provenance& provenance);

}  // namespace isbs
