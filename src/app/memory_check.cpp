#include "app/memory_check.hpp"

#include <fmt/format.h>

#include <cmath>

#include "app/memory_available.hpp"
#include "app/memory_estimate.hpp"
#include "config/config_error.hpp"
#include "model/cg_model.hpp"

namespace tribosph::app {
namespace {

std::string format_bytes(double bytes) {
    if (!std::isfinite(bytes)) return "unlimited";
    if (bytes < 1024.0 * 1024.0 * 1024.0) return fmt::format("{:.1f} MiB", bytes / (1 << 20));
    return fmt::format("{:.3g} GiB", bytes / (1 << 30));
}

MemoryEstimate estimate(const config::Config& config, int ranks, bool restart) {
    return estimate_memory(model::build_cg_model(config), config, ranks, restart);
}

/// The fewest ranks, up to 2^20, whose largest would need at most `bytes`; 0 if none would.
int ranks_needed(const config::Config& config, bool restart, double bytes) {
    constexpr int most = 1 << 20;
    int high = 1;
    while (high < most && estimate(config, high, restart).bytes_per_rank > bytes) high *= 2;
    if (estimate(config, high, restart).bytes_per_rank > bytes) return 0;
    int low = high / 2;  // low does not fit (or is 0)
    while (high - low > 1) {
        const int mid = (low + high) / 2;
        (estimate(config, mid, restart).bytes_per_rank > bytes ? low : high) = mid;
    }
    return high;
}

}  // namespace

void check_memory(const config::Config& config, const parallel::Communicator& comm, bool restart) {
    if (config.run.skip_memory_check) return;
    const MemoryEstimate need = estimate(config, comm.size(), restart);
    const MemoryAvailable mine = memory_available(local_rank_count());
    const double available = comm.min(mine.bytes);
    if (need.bytes_per_rank <= available) return;
    const int fit =
        static_cast<int>(std::floor(available * local_rank_count() / need.bytes_per_rank));
    const int enough = ranks_needed(config, restart, available);
    const std::string more =
        enough > 0
            ? fmt::format("on {} ranks, each with {} to itself, it would need about {} per rank",
                          enough, format_bytes(available),
                          format_bytes(estimate(config, enough, restart).bytes_per_rank))
            : std::string(
                  "no number of ranks brings it below that (every rank holds at least its "
                  "ghosts, the lattice planes of its neighbours within the list radius)");
    throw config::ConfigError(fmt::format(
        "run: not enough memory: the model ({} particles{}) needs about {} per rank{}, but this "
        "process may use {} ({}); {} rank{} of this size would fit here, and {}. Choose a "
        "coarser model.n_l or a smaller system, or set run.skip_memory_check = true to start "
        "anyway",
        need.particles, comm.size() > 1 ? fmt::format(" on {} ranks", comm.size()) : "",
        format_bytes(need.bytes_per_rank), restart ? " to restart" : "", format_bytes(available),
        mine.limit, fit, fit == 1 ? "" : "s", more));
}

std::string memory_table(const config::Config& config, int ranks) {
    const MemoryEstimate e = estimate(config, ranks, false);
    const MemoryAvailable a = memory_available(1);
    std::string s;
    s += fmt::format("memory per rank        {} ({} rank{}, {} particles on the largest)\n",
                     format_bytes(e.bytes_per_rank), e.ranks, e.ranks == 1 ? "" : "s",
                     e.particles_per_rank);
    s += fmt::format("memory available       {} ({})\n", format_bytes(a.bytes), a.limit);
    return s;
}

nlohmann::json memory_json(const config::Config& config, int ranks) {
    const MemoryEstimate e = estimate(config, ranks, false);
    const MemoryAvailable a = memory_available(1);
    return {{"ranks", e.ranks},
            {"particles_per_rank", e.particles_per_rank},
            {"memory_per_rank_bytes", e.bytes_per_rank},
            {"memory_available_bytes",
             std::isfinite(a.bytes) ? nlohmann::json(a.bytes) : nlohmann::json(nullptr)},
            {"memory_available_limit", a.limit}};
}

}  // namespace tribosph::app
