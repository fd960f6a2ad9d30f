#include "toml_strings.h"

namespace isbs {
namespace {

/// How many `c` stand in a row from text[i], counted up to `limit` (so that a long
/// run costs no more than `limit` steps, however often it is looked at).
std::size_t run_of(std::string_view text, std::size_t i, char c, std::size_t limit) {
    std::size_t n = 0;
    while (n < limit && i + n < text.size() && text[i + n] == c) ++n;
    return n;
}

/// The escaped character of a backslash at text[i] is text[i + 1], unless that is a
/// newline or past the end: the index after the escape.
std::size_t past_escape(std::string_view text, std::size_t i) {
    return i + 1 < text.size() && text[i + 1] != '\n' ? i + 2 : i + 1;
}

}  // namespace

std::size_t toml_string_end(std::string_view text, std::size_t begin) {
    const char quote = text[begin];
    const bool escapes = quote == '"';
    // Single-line: up to the closing delimiter or the end of the line.
    if (run_of(text, begin, quote, 3) < 3) {
        std::size_t i = begin + 1;
        while (i < text.size() && text[i] != '\n') {
            if (text[i] == quote) return i + 1;
            i = escapes && text[i] == '\\' ? past_escape(text, i) : i + 1;
        }
        return i;
    }
    // Multi-line: up to a run of three to five delimiters, of which the first two at
    // most are text.
    std::size_t i = begin + 3;
    while (i < text.size()) {
        if (text[i] == quote) {
            const std::size_t run = run_of(text, i, quote, 5);
            if (run >= 3) return i + run;
            i += run;
        } else {
            i = escapes && text[i] == '\\' ? past_escape(text, i) : i + 1;
        }
    }
    return text.size();
}

}  // namespace isbs
