// libFuzzer target: the record decoder (campaigns/record_reader.h) on arbitrary slot
// bytes (the input: record_decoder_input.h). RecordChecker::read must say the slot was
// never finished, decode it, or refuse it with an InputError naming it; any other
// exception, a crash or a sanitizer finding (a float-to-integer overflow above all) is
// a defect. scripts/fuzz.sh seeds it with slots of real runs (fuzz_record_seeds), so
// that mutations start from records that decode.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "campaign_file.h"
#include "input_error.h"
#include "record_decoder_input.h"
#include "record_reader.h"

namespace {

struct Decoder {
    explicit Decoder(const std::string& path) : file(path), campaign(isbs::load_campaign(path)), checker(campaign) {}
    std::string file;
    isbs::Campaign campaign;
    isbs::RecordChecker checker;  // refers to `campaign`
};

const std::vector<std::unique_ptr<Decoder>>& decoders() {
    static const auto all = [] {
        std::vector<std::unique_ptr<Decoder>> list;
        for (const char* path : isbs::fuzz::kDecoderCampaigns) list.push_back(std::make_unique<Decoder>(path));
        return list;
    }();
    return all;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using isbs::fuzz::kPrefixBytes;
    if (size < kPrefixBytes) return 0;
    const Decoder& decoder = *decoders()[data[0] % decoders().size()];
    const isbs::RecordLayout& layout = decoder.checker.layout();
    std::uint32_t index = 0;
    for (std::size_t b = 0; b < isbs::fuzz::kSlotIndexBytes; ++b) index |= std::uint32_t{data[1 + b]} << (8 * b);
    const std::size_t slot = index % layout.slots();
    const auto [stratum, run] = layout.item_position(slot / layout.configurations());
    const auto configuration = static_cast<int>(slot % layout.configurations());

    std::vector<double> doubles(decoder.checker.codec().length(), 0.0);
    std::memcpy(doubles.data(), data + kPrefixBytes, std::min(size - kPrefixBytes, doubles.size() * sizeof(double)));
    isbs::RunRecord record;
    try {
        (void)decoder.checker.read(doubles, {decoder.file, stratum, run, configuration}, record);
    } catch (const isbs::InputError&) {
    }
    return 0;
}
