#include "stopping_rule.h"

#include <chrono>
#include <memory>

#include "campaign_statistics.h"

namespace isbs {

std::function<bool(long runs_done)> stopping_rule(const Campaign& campaign, const Checkpoint& checkpoint) {
    if (!campaign.max_wall_time_s && !campaign.target_half_width) return {};
    const auto started = std::chrono::steady_clock::now();
    const auto half_width = std::make_shared<OverrunHalfWidth>(campaign);
    return [&campaign, &checkpoint, started, half_width](long runs_done) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        if (campaign.max_wall_time_s && elapsed >= *campaign.max_wall_time_s) return true;
        return campaign.target_half_width && half_width->after(checkpoint, runs_done) <= *campaign.target_half_width;
    };
}

}  // namespace isbs
