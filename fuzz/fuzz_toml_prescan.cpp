// libFuzzer target: the TOML nesting pre-scan (core/toml_depth.h), then toml++ on
// whatever it lets through — the one parse of every isbs TOML file (parse_toml). Either
// may refuse the bytes with an InputError (too deep, or a TOML syntax error: exit 2 in
// the CLI); a crash, above all a stack overflow in toml++ on a file the pre-scan passed,
// or a sanitizer finding is a defect. A bypass needs a key thousands of parts long
// after the string form that hides it, so scripts/fuzz.sh runs it with inputs up to
// 256 KB and seeds it with such files (fuzz/toml_seeds.py).

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "input_error.h"
#include "toml_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        (void)isbs::parse_toml(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.toml");
    } catch (const isbs::InputError&) {
    }
    return 0;
}
