#pragma once
// The records of one block of progress units [begin, end), held in memory: the
// slots RecordLayout::unit_slot_ranges names, stratum by stratum, in one buffer.
// An MPI worker runs its block into one and sends the buffer as it is; rank 0 writes
// it to the checkpoint range by range.

#include <span>
#include <vector>

#include "record_layout.h"
#include "record_store.h"

namespace isbs {

class BlockRecords final : public RecordStore {
public:
    BlockRecords(const RecordLayout& layout, long begin_units, long end_units, std::size_t record_length);

    std::size_t record_length() const override { return record_length_; }
    /// Slots outside the block are refused (std::out_of_range): the engine never touches them.
    void write(std::size_t first_slot, std::span<const double> records) override;
    void read_many(std::size_t first_slot, std::size_t count, std::span<double> records) const override;
    /// Nothing: a block held in memory starts empty.
    std::vector<std::pair<std::size_t, std::size_t>> written_slot_ranges() const override { return {}; }
    const std::string& name() const override { return name_; }

    /// The block's records, range after range (what goes over the wire).
    std::span<double> buffer() { return buffer_; }
    std::span<const double> buffer() const { return buffer_; }
    /// (first slot, slot count) of each range, in buffer order.
    const std::vector<std::pair<std::size_t, std::size_t>>& ranges() const { return ranges_; }

private:
    /// Where slot `slot`'s record starts in the buffer (checks the `count` slots after it fit).
    std::size_t offset(std::size_t slot, std::size_t count) const;

    std::vector<std::pair<std::size_t, std::size_t>> ranges_;
    std::vector<std::size_t> starts_;  ///< each range's first double in the buffer
    std::vector<double> buffer_;
    std::size_t record_length_;
    std::string name_;
};

}  // namespace isbs
