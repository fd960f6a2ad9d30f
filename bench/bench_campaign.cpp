// Campaign throughput (landings per second, wall clock) of the smoke campaign on 1
// and 2 threads, the engine's whole path: sampling, landings, checkpoint writes.
// Run: build/bench/isbs_bench_campaign

#include <benchmark/benchmark.h>

#include <filesystem>

#include "campaign_file.h"
#include "checkpoint.h"
#include "engine.h"
#include "record_codec.h"

using namespace isbs;

namespace {

void BM_SmokeCampaign(benchmark::State& state) {
    const Campaign campaign = load_campaign(std::string(ISBS_SOURCE_DIR) + "/campaigns/smoke.toml");
    const auto path = std::filesystem::temp_directory_path() / "isbs-bench-checkpoint.bin";
    EngineOptions options;
    options.threads = static_cast<int>(state.range(0));
    for (auto _ : state) {
        Checkpoint checkpoint(path.string(), RecordCodec(campaign), false);
        benchmark::DoNotOptimize(run_campaign(campaign, checkpoint, options));
    }
    std::filesystem::remove(path);
    const double landings = static_cast<double>(campaign.runs * static_cast<long>(campaign.configurations.size()));
    state.counters["landings_per_s"] =
        benchmark::Counter(landings * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_SmokeCampaign)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);
BENCHMARK_MAIN();
