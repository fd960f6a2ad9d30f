// Writes seeds of fuzz_record_decoder: runs each campaign of kDecoderCampaigns in
// memory (the engine, as `isbs run` does) and writes COUNT of its slots, spread over
// the campaign, as decoder inputs (record_decoder_input.h) into DIR.
// Usage: fuzz_record_seeds DIR [COUNT]

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "block_records.h"
#include "campaign_file.h"
#include "engine.h"
#include "record_decoder_input.h"
#include "record_layout.h"
#include "record_reader.h"

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: fuzz_record_seeds DIR [COUNT]\n");
        return 2;
    }
    const std::string directory = argv[1];
    const std::size_t count = argc == 3 ? std::strtoul(argv[2], nullptr, 10) : 32;
    for (std::size_t c = 0; c < isbs::fuzz::kDecoderCampaigns.size(); ++c) {
        const isbs::Campaign campaign = isbs::load_campaign(isbs::fuzz::kDecoderCampaigns[c]);
        const isbs::RecordChecker checker(campaign);
        const isbs::RecordLayout& layout = checker.layout();
        isbs::BlockRecords store(layout, 0, layout.units(), checker.codec().length());
        isbs::run_campaign(campaign, store, {});
        std::set<std::size_t> slots;
        for (std::size_t k = 0; k < count; ++k) slots.insert(k * layout.slots() / count);
        std::vector<double> record(checker.codec().length());
        for (const std::size_t slot : slots) {
            store.read(slot, record);
            std::string input(1, static_cast<char>(c));
            for (std::size_t b = 0; b < isbs::fuzz::kSlotIndexBytes; ++b) input += static_cast<char>(slot >> (8 * b));
            input.append(reinterpret_cast<const char*>(record.data()), record.size() * sizeof(double));
            std::ofstream(directory + "/seed-" + std::to_string(c) + "-" + std::to_string(slot), std::ios::binary)
                << input;
        }
    }
    return 0;
}
