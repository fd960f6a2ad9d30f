#pragma once
// Reads a campaign's finished records back: every record is checked (every field
// against the campaign and the slot it sits in, and its seal: record_codec.h) before
// anything uses it, so that a corrupted file or a foreign record is named, never
// counted.

#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "campaign.h"
#include "record_codec.h"
#include "record_layout.h"
#include "record_store.h"
#include "run_record.h"
#include "strata.h"

namespace isbs {

/// Where a slot sits: the (stratum, run, configuration) it must hold, and its file.
struct SlotAddress {
    const std::string& file;
    int stratum;
    long run;
    int configuration;
};

/// Decodes and checks the records of one campaign: its strata, its codec, and the
/// range each input may take, worked out once.
class RecordChecker {
public:
    explicit RecordChecker(const Campaign& campaign);

    const std::vector<Stratum>& strata() const { return strata_; }
    const RecordCodec& codec() const { return codec_; }
    const RecordLayout& layout() const { return codec_.layout(); }

    /// Decodes the slot's doubles into `record`: false when it was never finished;
    /// InputError naming the file, the record and the field when it is corrupt or
    /// holds a record that does not belong there (another campaign's or slot's).
    bool read(std::span<const double> slot, const SlotAddress& address, RunRecord& record) const;

private:
    /// The first field of a decoded record that the campaign rules out, or "".
    std::string misplaced_field(const RunRecord& record, const SlotAddress& address) const;

    const Campaign& campaign_;
    std::vector<Stratum> strata_;
    RecordCodec codec_;
    std::vector<std::pair<double, double>> input_ranges_;  ///< per input: [low, high] (runway: category indices)
};

/// Calls `visit` for every record of progress units [units_begin, units_end)
/// (record_layout.h) in index order: stratum by stratum, run by run, configuration by
/// configuration, with the stratified twins filled in from the no-fault stratum (read
/// from before the range where a stratum's runs there need it); InputError naming the
/// first missing or corrupt record.
void for_each_record(const Campaign& campaign, const RecordStore& store, long units_begin, long units_end,
                     const std::function<void(const RunRecord&)>& visit);
/// Every record done after `units_done` units: for_each_record over [0, units_done).
void for_each_record(const Campaign& campaign, const RecordStore& store, long units_done,
                     const std::function<void(const RunRecord&)>& visit);

}  // namespace isbs
