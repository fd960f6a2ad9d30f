#pragma once
// Where each run's records live, and how a campaign's progress is counted: the one
// place that knows the checkpoint's slot order (engine, run, merge, MPI and the
// readers all ask it).
//
// Slots: stratum by stratum, run by run, configuration by configuration; stratum s
// holds n_s runs (allocation.h). Progress is counted in units u ∈ [0, U], U =
// campaign.runs = the largest n_s: after u units stratum s has done runs
// [0, ⌊n_s·u/U⌋), so blocks, shards and stopping rules advance every stratum in
// proportion (with equal runs a unit is a run of every stratum).

#include <cstddef>
#include <utility>
#include <vector>

#include "campaign.h"

namespace isbs {

class RecordLayout {
public:
    explicit RecordLayout(const Campaign& campaign);

    int strata() const { return static_cast<int>(runs_.size()); }
    std::size_t configurations() const { return configurations_; }
    long runs(int stratum) const { return runs_[static_cast<std::size_t>(stratum)]; }
    long units() const { return units_; }

    /// Runs of stratum s done after `units` units: ⌊n_s · units / U⌋.
    long runs_within(int stratum, long units) const;

    /// (stratum, run) items in all, and the index of one (slot / configurations).
    std::size_t items() const { return offsets_.back(); }
    std::size_t item(int stratum, long run) const {
        return offsets_[static_cast<std::size_t>(stratum)] + static_cast<std::size_t>(run);
    }
    /// The (stratum, run) of an item index.
    std::pair<int, long> item_position(std::size_t item) const;

    std::size_t slots() const { return items() * configurations_; }
    /// The slots of units [begin, end): per stratum, (first slot, slot count) — each
    /// stratum's runs there are consecutive slots.
    std::vector<std::pair<std::size_t, std::size_t>> unit_slot_ranges(long begin, long end) const;
    std::size_t slot(int stratum, long run, int configuration) const {
        return item(stratum, run) * configurations_ + static_cast<std::size_t>(configuration);
    }

private:
    std::vector<long> runs_;
    std::vector<std::size_t> offsets_;  ///< first item of each stratum, then the total
    std::size_t configurations_;
    long units_;
};

}  // namespace isbs
