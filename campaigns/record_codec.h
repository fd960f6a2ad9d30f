#pragma once
// The fixed-length encoding of a campaign's records (the checkpoint's slot), sealed to
// the campaign and the slot: a record's checksum is the CRC-32C of (the campaign hash,
// the slot index, the record's fields), so a record that this campaign did not write
// in this slot (one from a campaign with another seed or file, or moved from another
// slot) never verifies, whatever its values. The one encoder of records: it takes the
// campaign, so no record can be written without its seal.
//
// A slot: run, stratum, configuration, weight; the inputs; per fault its presence,
// onset, two severities, sensor mode and mode value; the result fields
// (result_fields()); the twin's source, status, stop distance and integrator steps;
// the checksum; a marker written last. Null values are NaN.

#include <cstddef>
#include <span>
#include <string>

#include "campaign.h"
#include "record_layout.h"
#include "run_record.h"

namespace isbs {

class RecordCodec {
public:
    /// The codec of `campaign`'s records: its inputs, faults and slots, its hash.
    explicit RecordCodec(const Campaign& campaign);

    std::size_t length() const { return length_; }  ///< doubles per record, checksum and marker included
    const RecordLayout& layout() const { return layout_; }
    const std::string& campaign_hash() const { return campaign_hash_; }

    /// Encodes `record` for its own slot, layout().slot(stratum, run, configuration), sealed.
    void encode(const RunRecord& record, std::span<double> slot) const;

    enum class Slot { empty, finished, corrupt };
    /// `empty`: never finished (no marker). `finished`: decoded into `record`.
    /// `corrupt`: a value no encoder writes; `defect` (when given) names the field and
    /// the reason. The seal is checked apart (sealed_for), after the campaign's own
    /// checks have had the chance to name a field.
    Slot decode(std::span<const double> slot, RunRecord& record, std::string* defect = nullptr) const;
    /// True when a finished slot's checksum is this campaign's seal of its fields at
    /// slot `index`.
    bool sealed_for(std::span<const double> slot, std::size_t index) const;

private:
    /// The CRC-32C of (campaign hash, slot `index`, the fields of `slot`).
    double seal(std::span<const double> slot, std::size_t index) const;

    std::size_t inputs_, faults_, length_;
    std::string campaign_hash_;
    RecordLayout layout_;
};

}  // namespace isbs
