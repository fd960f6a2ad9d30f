#pragma once
// The checkpoint of a campaign: a binary file of fixed-length record slots, one per
// (stratum, run, configuration), written in place as runs finish (any order, any
// thread) and read back in index order. A slot that was never finished carries no
// marker, so an interrupted campaign loses only the runs that were in flight.
//
// Layout: a 64-byte header (magic "ISBSCKP3", the campaign hash as 16 hex digits,
// record length and slot count as little-endian uint64, zero padding), then the
// slots, each `record_length` native doubles sealed to the campaign and the slot
// (record_codec.h). A file of an older version is refused by name: its records'
// checksums are not sealed, so it cannot be verified (re-run).

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "record_codec.h"
#include "record_store.h"

namespace isbs {

class Checkpoint final : public RecordStore {
public:
    /// Creates (resume = false: a new file that replaces whatever entry `path` names,
    /// never following a link: new_file.h) or reopens (resume = true: the file must
    /// exist, not as a link, and match the campaign) the checkpoint at `path` of the
    /// records `codec` encodes (its campaign hash, record length and slot count).
    Checkpoint(std::string path, const RecordCodec& codec, bool resume);
    ~Checkpoint() override;
    Checkpoint(const Checkpoint&) = delete;
    Checkpoint& operator=(const Checkpoint&) = delete;

    std::size_t record_length() const override { return record_length_; }
    std::size_t slots() const { return slots_; }

    void write(std::size_t first_slot, std::span<const double> records) override;
    void read_many(std::size_t first_slot, std::size_t count, std::span<double> records) const override;

    /// The ranges [first, last) of slots that may hold records: the file's data
    /// extents (SEEK_DATA/SEEK_HOLE), so that a resume reads what was written, not every
    /// slot of a huge campaign (a file system without holes gives the whole file).
    std::vector<std::pair<std::size_t, std::size_t>> written_slot_ranges() const override;

    /// The bytes the file takes once every slot is written.
    std::uintmax_t full_size_bytes() const { return kHeaderBytes + slots_ * record_length_ * sizeof(double); }

    const std::string& path() const { return path_; }
    const std::string& name() const override { return path_; }

private:
    static constexpr std::size_t kHeaderBytes = 64;
    std::string path_;
    std::size_t record_length_, slots_;
    int fd_ = -1;
};

}  // namespace isbs
