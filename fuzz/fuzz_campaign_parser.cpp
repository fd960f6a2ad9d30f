// libFuzzer target: the campaign parser and validator on arbitrary bytes. Bad input
// must end in an InputError (exit 2 in the CLI); any other exception, a crash or a
// sanitizer finding is a defect. Run it with scripts/fuzz.sh.

#include <cstddef>
#include <cstdint>
#include <string>

#include "campaign_file.h"
#include "input_error.h"
#include "strata.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const isbs::Campaign campaign = isbs::parse_campaign(text, "fuzz.toml");
        // What every command does next with a valid campaign.
        if (isbs::campaign_strata(campaign).empty()) __builtin_trap();
        (void)isbs::residual_mass(campaign);
    } catch (const isbs::InputError&) {
    }
    return 0;
}
