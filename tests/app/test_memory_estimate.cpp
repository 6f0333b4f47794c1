// The memory estimate (app/memory_estimate.cpp) against the peaks it was calibrated on: the
// measured peak RSS of `tribosph run` (README: Memory) on 1, 2 and 3 ranks; the estimate must be
// at or above each measurement and at most 7 % above it.
#include <gtest/gtest.h>

#include "app/memory_estimate.hpp"
#include "config/config_loader.hpp"

namespace tribosph::app {
namespace {

constexpr double MiB = 1024.0 * 1024.0;

MemoryEstimate estimate(long n_l, int ranks, bool restart = false,
                        const std::vector<std::string>& more = {}) {
    std::vector<std::string> overrides = {"model.n_l=" + std::to_string(n_l)};
    overrides.insert(overrides.end(), more.begin(), more.end());
    const auto config = config::load_config(
        std::string(TRIBOSPH_SOURCE_DIR) + "/configs/paper/reference-432k.toml", overrides);
    const auto cg = model::build_cg_model(config.material, config.model, config.sph);
    return estimate_memory(cg, config, ranks, restart);
}

struct Measured {
    long n_l;
    int ranks;
    double peak_mib;
};

TEST(MemoryEstimate, IsAtOrJustAboveTheMeasuredPeaks) {
    for (const Measured m :
         {Measured{3000, 1, 28.3}, Measured{1000, 1, 338.4}, Measured{500, 1, 2622.9},
          Measured{3000, 2, 36.5}, Measured{3000, 3, 36.4}, Measured{1000, 2, 374.1},
          Measured{1000, 3, 308.9}}) {
        const double e = estimate(m.n_l, m.ranks).bytes_per_rank / MiB;
        EXPECT_GE(e, m.peak_mib) << "n_l " << m.n_l << ", " << m.ranks << " ranks";
        EXPECT_LE(e, 1.07 * m.peak_mib) << "n_l " << m.n_l << ", " << m.ranks << " ranks";
    }
    // A restart and a run with snapshots (432k, one rank).
    const double restart = estimate(1000, 1, true).bytes_per_rank / MiB;
    EXPECT_GE(restart, 527.6);
    EXPECT_LE(restart, 1.07 * 527.6);
    const double snapshots =
        estimate(1000, 1, false, {"run.snapshot_every=1"}).bytes_per_rank / MiB;
    EXPECT_GE(snapshots, 487.7);
    EXPECT_LE(snapshots, 1.07 * 487.7);
}

TEST(MemoryEstimate, CountsTheGhostsOfTheSlabs) {
    // 16k on 3 ranks: 3 lattice planes of 20 x 10 per body on each side of a middle slab
    // (README: 4 800 ghost copies over the 3 ranks).
    const MemoryEstimate e = estimate(3000, 3);
    EXPECT_EQ(e.particles, 16000);
    EXPECT_EQ(e.particles_per_rank, 5334 + 2 * 3 * 200 * 2);
    EXPECT_EQ(estimate(3000, 1).particles_per_rank, 16000);
}

TEST(MemoryEstimate, Rank0KeepsTheWholeModelsShare) {
    // The gathered checkpoint on rank 0 (360 B per particle) bounds the estimate from below
    // whatever the rank count.
    const MemoryEstimate many = estimate(1000, 1024);
    EXPECT_GT(many.bytes_per_rank, 360.0 * 432000);
    EXPECT_LT(many.bytes_per_rank, estimate(1000, 2).bytes_per_rank);
}

}  // namespace
}  // namespace tribosph::app
