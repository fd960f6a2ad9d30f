#include "toml_input.h"

#include "toml_depth.h"

namespace isbs {
namespace {

InputLocation location(const std::string& file, const toml::source_region& region, std::string key) {
    return {file, static_cast<int>(region.begin.line), std::move(key), static_cast<int>(region.begin.column)};
}

}  // namespace

toml::table parse_toml(std::string_view text, const std::string& source) {
    check_toml_depth(text, source);
    try {
        return toml::parse(text, source);
    } catch (const toml::parse_error& error) {
        throw InputError(location(source, error.source(), ""), "TOML syntax error: " + std::string(error.description()));
    }
}

InputLocation toml_location(const std::string& file, const toml::node& value, std::string key) {
    return location(file, value.source(), std::move(key));
}

InputLocation toml_location(const std::string& file, const toml::key& key, std::string name) {
    return location(file, key.source(), std::move(name));
}

}  // namespace isbs
