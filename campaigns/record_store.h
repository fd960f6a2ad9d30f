#pragma once
// Where the engine puts each finished run's record and reads finished ones back:
// fixed-length slots of doubles, indexed as RecordLayout says. The checkpoint file
// (checkpoint.h) is one; the records of one block held in memory (block_records.h,
// what an MPI worker sends) are another.

#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace isbs {

class RecordStore {
public:
    virtual ~RecordStore() = default;

    virtual std::size_t record_length() const = 0;
    /// Writes consecutive slots from `first_slot` on; safe from several threads.
    virtual void write(std::size_t first_slot, std::span<const double> records) = 0;
    /// Reads `count` consecutive slots from `first_slot` on (zeros where nothing was written).
    virtual void read_many(std::size_t first_slot, std::size_t count, std::span<double> records) const = 0;
    void read(std::size_t slot, std::span<double> record) const { read_many(slot, 1, record); }
    /// The ranges [first, last) of slots that may hold records (ascending); the engine
    /// reads only these to find what an earlier attempt finished.
    virtual std::vector<std::pair<std::size_t, std::size_t>> written_slot_ranges() const = 0;
    /// What names the store in messages (the checkpoint's path).
    virtual const std::string& name() const = 0;
};

}  // namespace isbs
