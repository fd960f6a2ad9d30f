#pragma once
// Where a TOML string ends, read exactly as TOML v1.0 reads it (toml.io/en/v1.0.0#string),
// so that a scan of a file's structure skips strings whole and nothing else.
//
//   basic       "…"        backslash escapes (\" \\ \uXXXX …); ends at its line
//   literal     '…'        no escapes;                          ends at its line
//   multi-line  """…"""    escapes, line-ending backslash;  '''…''' no escapes
//
// In a multi-line string one or two delimiter characters in a row are text; a run of
// three to five closes it, the run's first one or two being its last characters
// (`"""a""""` is the text `a"`). A backslash escapes the one character after it, never
// a newline or the end of the text: `"a\` ends with its line like any unterminated
// single-line string, a syntax error the parser reports.

#include <cstddef>
#include <string_view>

namespace isbs {

/// `text[begin]` opens a string (`"` or `'`): the index just past its closing
/// delimiter; for a single-line string left open, the index of the newline ending its
/// line (or text.size()); for a multi-line one left open, text.size().
std::size_t toml_string_end(std::string_view text, std::size_t begin);

}  // namespace isbs
