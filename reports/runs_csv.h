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
#include "record_store.h"
#include "run_record.h"
#include "strata.h"

namespace isbs {

/// The column names of runs.csv.
std::vector<std::string> run_columns(const Campaign& campaign);

/// One record's cells, in column order, as runs.csv writes them.
std::vector<std::string> run_cells(const Campaign& campaign, const std::vector<Stratum>& strata,
                                   const RunRecord& record);

/// runs.csv line by line as the records are read (campaign_files.h reads them once, for
/// every writer): the header at construction, then one line per record given.
class RunsCsvWriter {
public:
    RunsCsvWriter(std::ostream& out, const Campaign& campaign);
    void write(const RunRecord& record);

private:
    std::ostream& out_;
    const Campaign& campaign_;
    std::vector<Stratum> strata_;
};

/// The whole runs.csv of the first `runs_done` progress units of `store`.
void write_runs_csv(std::ostream& out, const Campaign& campaign, const RecordStore& store, long runs_done);

}  // namespace isbs
