#include "pick_freeze.h"

#include <algorithm>
#include <stdexcept>

namespace isbs {

PickFreezeCell pick_freeze_cell(long evaluation, long base_rows) {
    if (base_rows < 1 || evaluation < 0)
        throw std::invalid_argument("a pick-freeze design needs base_rows >= 1 and evaluation >= 0");
    return {evaluation % base_rows, static_cast<std::size_t>(evaluation / base_rows)};
}

void pick_freeze_point(std::span<const double> design_point, std::size_t block, std::span<double> out) {
    const std::size_t inputs = out.size();
    if (design_point.size() != 2 * inputs || block > inputs + 1)
        throw std::invalid_argument("a pick-freeze point of d inputs needs a 2d-coordinate design point and block <= d + 1");
    const auto a_row = design_point.first(inputs);
    const auto b_row = design_point.last(inputs);
    std::copy(block == 1 ? b_row.begin() : a_row.begin(), block == 1 ? b_row.end() : a_row.end(), out.begin());
    if (block >= 2) out[block - 2] = b_row[block - 2];
}

}  // namespace isbs
