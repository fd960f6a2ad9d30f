#pragma once
// report.html: one self-contained page (inline CSS and SVG, no scripts, no network)
// that a safety engineer reads in a browser or prints — the verdict, the campaign,
// per-configuration statistics, hazard classification, plots, the worst runs with
// the command that replays each (their traces re-simulated), and provenance.

#include <ostream>
#include <string>

#include "campaign_statistics.h"
#include "checkpoint.h"
#include "summary_json.h"

namespace isbs {

/// Writes the report; re-simulates the worst runs' traces (`worst_runs` of them).
void write_html_report(std::ostream& out, const Campaign& campaign, const Checkpoint& checkpoint,
                       const CampaignStatistics& statistics, const Provenance& provenance, int worst_runs = 5);

/// A subset campaign's (mode = "subset": no runs recorded) DIR/report.html and DIR/junit.xml,
/// each whole or not at all.
void write_subset_report_files(const std::string& dir, const Campaign& campaign, const CampaignStatistics& statistics,
                               const Provenance& provenance);

/// Writes DIR/report.html, DIR/junit.xml, DIR/cutsets.csv and DIR/fault_trees.xml, each
/// whole or not at all.
void write_report_files(const std::string& dir, const Campaign& campaign, const Checkpoint& checkpoint,
                        const CampaignStatistics& statistics, const Provenance& provenance);

}  // namespace isbs
