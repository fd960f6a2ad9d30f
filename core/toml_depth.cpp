#include "toml_depth.h"

#include <vector>

#include "input_error.h"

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
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
            if (open.empty()) in_key = true, key_parts = 1;
            continue;
        }
        if (c == '#') {  // a comment, to the end of the line
            while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
            continue;
        }
        if (c == '"' || c == '\'') {  // a string: skip it whole (multi-line ones count their lines)
            const bool multi = text.substr(i, 3) == std::string(3, c);
            const std::string_view close = multi ? text.substr(i, 3) : text.substr(i, 1);
            std::size_t j = i + close.size();
            while (j < text.size() && text.substr(j, close.size()) != close) {
                if (text[j] == '\\' && c == '"') ++j;
                else if (text[j] == '\n') ++line;
                ++j;
            }
            i = j + close.size() - 1;
            continue;
        }
        if (c == '[' || c == '{') {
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
    }
}

}  // namespace isbs
