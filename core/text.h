#pragma once
// The small text kit every message and writer uses: number formatting, XML/HTML
// escaping, UTF-8 validation and FNV-1a hashing, each written once.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace isbs {

inline constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ULL;

/// FNV-1a 64 of `bytes`, continued from `hash`: for each byte b,
/// h = (h xor b) · 1099511628211 mod 2^64.
constexpr std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash = kFnvOffsetBasis) noexcept {
    for (const char c : bytes) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 1099511628211ULL;
    }
    return hash;
}

/// The 16 lowercase hex digits of `value`.
std::string hex16(std::uint64_t value);

/// The shortest decimal text that reads back as the same double (locale-independent).
std::string shortest_text(double value);

/// `value` to `digits` significant digits, as printf's %.*g (locale-independent):
/// 6 is what an iostream shows, 12 hides a sum's last-bit noise (0.9700000000000001 → 0.97).
std::string significant_text(double value, int digits);

/// Text for XML or HTML content and attribute values: & < > " ' as references, and
/// the control characters XML 1.0 forbids (all below U+0020 but tab, LF, CR) as U+FFFD.
std::string xml_escape(std::string_view text);

/// True when `bytes` is well-formed UTF-8 (RFC 3629: shortest forms only, no
/// surrogates, nothing above U+10FFFF).
bool is_valid_utf8(std::string_view bytes);

/// The items with `separator` between them: the lists of allowed values in messages.
std::string join(const std::vector<std::string>& items, std::string_view separator);

}  // namespace isbs
