#include "record_layout.h"

#include <algorithm>

namespace isbs {

RecordLayout::RecordLayout(const Campaign& campaign)
    : runs_(campaign.stratum_runs), configurations_(campaign.configurations.size()), units_(campaign.runs) {
    offsets_.push_back(0);
    for (const long n : runs_) offsets_.push_back(offsets_.back() + static_cast<std::size_t>(n));
}

long RecordLayout::runs_within(int stratum, long units) const {
    const long n = runs(stratum);
    if (n == units_) return units;
    return static_cast<long>(static_cast<long long>(n) * units / units_);  // n, U ≤ 1e8: no overflow
}

std::vector<std::pair<std::size_t, std::size_t>> RecordLayout::unit_slot_ranges(long begin, long end) const {
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    for (int s = 0; s < strata(); ++s) {
        const long first = runs_within(s, begin);
        ranges.emplace_back(slot(s, first, 0), static_cast<std::size_t>(runs_within(s, end) - first) * configurations_);
    }
    return ranges;
}

std::pair<int, long> RecordLayout::item_position(std::size_t item) const {
    const auto after = std::upper_bound(offsets_.begin(), offsets_.end(), item);
    const auto stratum = static_cast<std::size_t>(after - offsets_.begin()) - 1;
    return {static_cast<int>(stratum), static_cast<long>(item - offsets_[stratum])};
}

}  // namespace isbs
