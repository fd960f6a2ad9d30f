#pragma once
// The one way isbs writes JSON (summary.json, shard.json, every --json): indented by
// two spaces, ending in a newline, and never failing on bytes. Campaign file paths are
// refused up front unless they are valid UTF-8 (campaign_file.h), so that the outputs
// name their file exactly; any other string that is not (a host name, say) is written
// with U+FFFD for each bad byte (nlohmann's error_handler_t::replace) rather than
// thrown after the work is done.

#include <string>

#include <nlohmann/json.hpp>

namespace isbs {

std::string json_text(const nlohmann::ordered_json& value);

}  // namespace isbs
