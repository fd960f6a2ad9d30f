#pragma once
// report.html: one self-contained page (inline CSS and SVG, no scripts, no network)
// that a safety engineer reads in a browser or prints — the verdict, the campaign,
// per-configuration statistics, hazard classification, plots, the worst runs with
// the command that replays each (their traces re-simulated), and provenance.

#include <ostream>
#include <string>

#include "campaign_statistics.h"
#include "campaign_rows.h"
#include "summary_json.h"

namespace isbs {

/// Writes the report from the campaign's rows (read once: campaign_files.h) and the
/// statistics made of them; re-simulates the worst runs' traces (`worst_runs` of them).
void write_html_report(std::ostream& out, const Campaign& campaign, const std::vector<Rows>& rows,
                       const CampaignStatistics& statistics, const Provenance& provenance, int worst_runs = 5);

/// A subset campaign's (mode = "subset": no runs recorded) report.
void write_subset_html_report(std::ostream& out, const Campaign& campaign, const CampaignStatistics& statistics,
                              const Provenance& provenance);

}  // namespace isbs
