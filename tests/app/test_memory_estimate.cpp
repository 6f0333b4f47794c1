// The memory estimate (app/memory_estimate.cpp) against the peaks it was calibrated on: the
// measured peak RSS of `tribosph run` (docs/mpi.md: Memory) on 1, 2, 3, 4 and 8 ranks; the estimate
// must be at or above each measurement and at most 7 % above it on one rank, 15 % on several
// (14 % for the smallest model on 2 ranks; it adds the largest block of each body with its halo);
// a restart's at most 7 % on one rank and 10 % on several (what a restart adds per owned
// particle is 657 B on 3 ranks and 705 B on 8: 2026-12-23).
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
    const auto cg = model::build_cg_model(config);
    return estimate_memory(cg, config, ranks, restart);
}

struct Measured {
    long n_l;
    int ranks;
    double peak_mib;
};

TEST(MemoryEstimate, IsAtOrJustAboveTheMeasuredPeaks) {
    for (const Measured m :
         {Measured{3000, 1, 31.2}, Measured{1000, 1, 362.5}, Measured{500, 1, 2781.5},
          Measured{3000, 2, 35.6}, Measured{3000, 3, 34.9}, Measured{1000, 2, 210.3},
          Measured{1000, 3, 167.1}, Measured{1000, 8, 95.6}, Measured{500, 4, 790.3},
          Measured{500, 8, 457.6}}) {
        const double e = estimate(m.n_l, m.ranks).bytes_per_rank / MiB;
        const double above = m.ranks == 1 ? 1.07 : 1.15;
        EXPECT_GE(e, m.peak_mib) << "n_l " << m.n_l << ", " << m.ranks << " ranks";
        EXPECT_LE(e, above * m.peak_mib) << "n_l " << m.n_l << ", " << m.ranks << " ranks";
    }
    // Restarts (432k, 1, 3 and 8 ranks), and a run with a snapshot every step (432k, one rank:
    // the writer's buffers only).
    for (const Measured m :
         {Measured{1000, 1, 503.8}, Measured{1000, 3, 257.4}, Measured{1000, 8, 131.9}}) {
        const double restart = estimate(m.n_l, m.ranks, true).bytes_per_rank / MiB;
        EXPECT_GE(restart, m.peak_mib) << m.ranks << " ranks";
        EXPECT_LE(restart, (m.ranks == 1 ? 1.07 : 1.10) * m.peak_mib) << m.ranks << " ranks";
    }
    const double snapshots =
        estimate(1000, 1, false, {"run.snapshot_every=1"}).bytes_per_rank / MiB;
    EXPECT_GE(snapshots, 364.8);
    EXPECT_LE(snapshots, 1.07 * 364.8);
}

TEST(MemoryEstimate, CountsTheLargestBlockOfEachBodyWithItsHalo) {
    // 16k on 3 ranks, cut in x slabs (the fewest ghosts): the middle slab of the 60 x 20 x 10
    // substrate (20 planes) and of the 20 x 20 x 10 slider (7 planes) with the 3 lattice planes
    // within the list radius on each side.
    const MemoryEstimate e = estimate(3000, 3);
    EXPECT_EQ(e.particles, 16000);
    EXPECT_EQ(e.particles_per_rank, (20 + 2 * 3) * 20 * 10 + (7 + 2 * 3) * 20 * 10);
    EXPECT_EQ(estimate(3000, 1).particles_per_rank, 16000);
    // N_l = 100 (432 M particles) on 4 096 ranks: the x-y grid leaves about one ghost per owned
    // particle (BENCHMARKS: projection), where slabs 1 plane wide would hold 7 planes each.
    const MemoryEstimate big = estimate(100, 4096);
    const double owned = static_cast<double>(big.particles) / 4096.0;
    EXPECT_GT(static_cast<double>(big.particles_per_rank), 1.5 * owned);
    EXPECT_LT(static_cast<double>(big.particles_per_rank), 2.5 * owned);
}

TEST(MemoryEstimate, NoRankKeepsTheWholeModel) {
    // Checkpoints and snapshots are written by every rank from its own arrays: the largest rank
    // shrinks with the rank count, down to its ghosts and the fixed part.
    const double one = estimate(500, 1).bytes_per_rank;
    EXPECT_LT(estimate(500, 8).bytes_per_rank, 0.18 * one);
    EXPECT_LT(estimate(500, 64).bytes_per_rank, estimate(500, 8).bytes_per_rank);
    EXPECT_LT(estimate(500, 8, false, {"run.snapshot_every=1"}).bytes_per_rank, 0.18 * one);
}

}  // namespace
}  // namespace tribosph::app
