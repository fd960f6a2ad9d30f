// `isbs merge DIR_1 … DIR_N --out DIR`: the shards of one campaign into the outputs a
// single process would have written (reports/campaign_merge.h).

#include <memory>

#include "campaign_merge.h"
#include "campaign_summary.h"
#include "commands.h"
#include "version.h"

namespace isbs::cli {
namespace {

struct MergeOptions {
    std::vector<std::string> shards;
    std::string out;
    std::string campaign;
};

int run_merge(const MergeOptions& options) {
    const WrittenCampaign merged =
        merge_campaign_shards(options.shards, options.out, options.campaign, {ISBS_VERSION, ISBS_GIT_COMMIT});
    return print_campaign_summary(*merged.campaign, merged.statistics, options.out);
}

}  // namespace

Command add_merge(CLI::App& app) {
    auto options = std::make_shared<MergeOptions>();
    app.add_option("shards", options->shards, "the shards' output folders (from isbs run --shard K/N)")->required();
    app.add_option("--out", options->out,
                   "the merged output folder; not a symbolic link, and an existing one holds only files isbs writes")
        ->required();
    app.add_option("--campaign", options->campaign, "the campaign file (default: the one the shards name)");
    return [options] { return run_merge(*options); };
}

}  // namespace isbs::cli
