#pragma once
// Catalogue tables indexed by an enum (fault_info, configuration_info): entry i must
// describe enumerator i, checked at compile time.

#include <cstddef>

namespace isbs {

/// True when every entry's `kind` is its own index.
template <class Table>
constexpr bool indexed_by_kind(const Table& table) {
    for (std::size_t i = 0; i < table.size(); ++i)
        if (static_cast<std::size_t>(table[i].kind) != i) return false;
    return true;
}

}  // namespace isbs
