#pragma once
// A guard before any TOML parse: toml++ parses dotted keys, table headers, arrays
// and inline tables recursively, so a file nested tens of thousands of levels deep
// overflows the stack. This scan counts the nesting without recursion, in one pass,
// and rejects a file deeper than kMaxTomlDepth with its line. It skips strings and
// comments exactly as TOML reads them (toml_strings.h): a string form it misread would
// hide the rest of the file from it and hand that to the parser unchecked.
//
// Each key and each bracket level is bounded alone, so the deepest tree a file that
// passes can build is about 64 · 65 tables (a 64-part key in each of 64 levels of
// inline tables), which toml++ parses and frees well within any stack.

#include <string>
#include <string_view>

namespace isbs {

/// Deeper than any isbs file needs by far, shallow enough for any stack.
inline constexpr int kMaxTomlDepth = 64;

/// InputError "FILE:LINE: nesting deeper than 64 levels …" when a key has more than
/// kMaxTomlDepth dotted parts or brackets and braces nest deeper than that.
void check_toml_depth(std::string_view text, const std::string& file);

}  // namespace isbs
