#include "block_records.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace isbs {

BlockRecords::BlockRecords(const RecordLayout& layout, long begin_units, long end_units, std::size_t record_length)
    : ranges_(layout.unit_slot_ranges(begin_units, end_units)),
      record_length_(record_length),
      name_("the records of units [" + std::to_string(begin_units) + ", " + std::to_string(end_units) + ")") {
    std::size_t doubles = 0;
    for (const auto& [first, count] : ranges_) {
        starts_.push_back(doubles);
        doubles += count * record_length;
    }
    buffer_.assign(doubles, 0.0);
}

std::size_t BlockRecords::offset(std::size_t slot, std::size_t count) const {
    const auto after = std::upper_bound(ranges_.begin(), ranges_.end(), slot,
                                        [](std::size_t s, const auto& range) { return s < range.first; });
    if (after != ranges_.begin()) {
        const auto i = static_cast<std::size_t>(after - ranges_.begin()) - 1;
        const auto& [first, slots] = ranges_[i];
        if (slot + count <= first + slots) return starts_[i] + (slot - first) * record_length_;
    }
    throw std::out_of_range("slots [" + std::to_string(slot) + ", " + std::to_string(slot + count) + ") are outside " +
                            name_);
}

void BlockRecords::write(std::size_t first_slot, std::span<const double> records) {
    const std::size_t at = offset(first_slot, records.size() / record_length_);
    std::copy(records.begin(), records.end(), buffer_.begin() + static_cast<std::ptrdiff_t>(at));
}

void BlockRecords::read_many(std::size_t first_slot, std::size_t count, std::span<double> records) const {
    const std::size_t at = offset(first_slot, count);
    std::copy_n(buffer_.begin() + static_cast<std::ptrdiff_t>(at), count * record_length_, records.begin());
}

}  // namespace isbs
