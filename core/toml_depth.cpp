#include "toml_depth.h"

#include <algorithm>
#include <vector>

#include "input_error.h"
#include "toml_strings.h"

namespace isbs {

void check_toml_depth(std::string_view text, const std::string& file) {
    int line = 1;
    std::vector<char> open;       // the brackets and braces open here, innermost last
    bool in_key = true;           // before '=' on a key line, in a header, or after '{' or ',' in an inline table
    int key_parts = 1;
    const auto fail = [&] {
        throw InputError({file, line, ""}, "nesting deeper than " + std::to_string(kMaxTomlDepth) +
                                               " levels (dotted keys, tables, arrays or inline tables)");
    };
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        // Strings (a quoted key part among them) and comments are skipped whole; the
        // newline that ends a comment or an unterminated string is read below.
        if (c == '"' || c == '\'') {
            const std::size_t end = toml_string_end(text, i);
            line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(i),
                                                text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
            i = end;
            continue;
        }
        if (c == '#') {
            i = std::min(text.find('\n', i), text.size());
            continue;
        }
        if (c == '\n') {
            ++line;
            if (open.empty()) in_key = true, key_parts = 1;
        } else if (c == '[' || c == '{') {
            open.push_back(c);
            if (static_cast<int>(open.size()) > kMaxTomlDepth) fail();
            in_key = c == '{' || (c == '[' && open.size() <= 2 && in_key);  // a header's name is a key
            key_parts = 1;
        } else if (c == ']' || c == '}') {
            if (!open.empty()) open.pop_back();
        } else if (c == '=') {
            in_key = false;
        } else if (c == ',') {
            in_key = !open.empty() && open.back() == '{';
            key_parts = 1;
        } else if (c == '.' && in_key) {
            if (++key_parts > kMaxTomlDepth) fail();
        }
        ++i;
    }
}

}  // namespace isbs
