// One paper-sim landing through the installed isbs::core: prints its stop distance
// with every digit, for comparison with `isbs simulate --json`.
#include <cstdio>

#include "landing.h"
#include "scenario.h"
#include "text.h"

int main() {
    const isbs::LandingResult result = isbs::simulate_landing(isbs::load_scenario("paper-sim").parameters);
    std::printf("%s\n", isbs::shortest_text(result.stop_distance_m).c_str());
    return result.stopped ? 0 : 1;
}
