#pragma once
// runs.csv: one row per run and configuration, in index order: run, stratum,
// configuration, weight, every sampled input, every campaign fault (present,
// onset, severities, sensor mode and value), and the per-run results. Numbers are
// written in their shortest exact form; null results and absent faults' draws are
// empty. No timing columns.

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "campaign.h"
#include "campaign_rows.h"
#include "record_store.h"
#include "run_record.h"
#include "strata.h"

namespace isbs {

/// The column names of runs.csv.
std::vector<std::string> run_columns(const Campaign& campaign);

/// One record's cells, in column order, as runs.csv writes them.
std::vector<std::string> run_cells(const Campaign& campaign, const std::vector<Stratum>& strata,
                                   const RunRecord& record);

/// Writes runs.csv of the first `runs_done` progress units of `store` and returns
/// their rows (read_rows): each record is decoded once, for runs.csv and for the rows
/// every other writer uses (campaign_files.h).
std::vector<Rows> write_runs_csv(std::ostream& out, const Campaign& campaign, const RecordStore& store, long runs_done);

}  // namespace isbs
