#include "app/memory_estimate.hpp"

#include <algorithm>
#include <cmath>

namespace tribosph::app {
namespace {

constexpr double MiB = 1024.0 * 1024.0;

// Calibration: peak RSS (Maximum resident set size of /usr/bin/time -v) of
//   tribosph run configs/paper/reference-432k.toml --out /tmp/x --force --quiet --set run.steps=2
// (with --set model.n_l=3000 / 1000 / 500 for 16k / 432k / 3 456k particles; 2 OpenMP threads,
// GCC 12, 2026-12-15). One rank:
//   N          measured     estimate    (fixed 17.4 MiB + 792 B per particle)
//   16 000     28.3 MiB     29.5 MiB    +4.2 %
//   432 000    338.4 MiB    343.7 MiB   +1.6 %
//   3 456 000  2 622.9 MiB  2 627.7 MiB +0.2 %
// (BENCHMARKS.md: 821 B per particle at 432k, 796 B at 3 456k, with the fixed part in them.)
constexpr double kSerialFixed = 17.4 * MiB;
constexpr double kSerialPerParticle = 792.0;

// Several ranks (mpirun -np P ... --set run.threads=1, each rank under /usr/bin/time; rank 0,
// which gathers the whole model for the checkpoint, is the largest):
//   N, P        rank 0 (owned + ghosts)  measured    estimate
//   16k, 2      8 000 + 1 200            36.5 MiB    38.8 MiB   +6.5 %
//   16k, 3      5 400 + 1 200            36.4 MiB    36.5 MiB   +0.4 %
//   432k, 2     216 000 + 10 800         374.1 MiB   378.7 MiB  +1.2 %
//   432k, 3     144 000 + 10 800         308.9 MiB   313.5 MiB  +1.5 %
// with fixed 25 MiB + 950 B per owned or ghost particle + 360 B per particle of the whole
// model (the gathered checkpoint). Not measured beyond 432k or 3 ranks.
constexpr double kParallelFixed = 25.0 * MiB;
constexpr double kParallelPerParticle = 950.0;
constexpr double kGatheredPerParticle = 360.0;

// A snapshot copies the whole model on rank 0 (432k, one rank, run.snapshot_every = 1: 487.7
// MiB, 349 B per particle above the run without; taken as 360). A restart holds the checkpoint
// it read and the lattice it checks it against while the simulation is built (432k, one rank:
// 527.6 MiB, 446 B per particle above the new run; taken as 460).
constexpr double kSnapshotPerParticle = 360.0;
constexpr double kRestartPerParticle = 460.0;

/// Ghost particles of a rank with `sides` slab boundaries: per body, the lattice planes within
/// the neighbour-list radius on each side (README: Running with MPI), at most the body's
/// particles of other ranks.
long ghosts(const model::CgModel& cg, const config::Config& config, int ranks, int sides) {
    const double radius = (config.sph.cutoff_h + config.neighbors.skin_h) * cg.h0_m;
    const long planes = static_cast<long>(std::floor(radius / cg.a_cg_m));
    long total = 0;
    for (const auto* body : {&cg.slider, &cg.substrate}) {
        const long plane = body->cells[1] * body->cells[2];
        total += std::min(sides * planes * plane, body->count() - body->count() / ranks);
    }
    return total;
}

}  // namespace

MemoryEstimate estimate_memory(const model::CgModel& cg, const config::Config& config, int ranks,
                               bool restart) {
    MemoryEstimate e;
    e.ranks = std::max(ranks, 1);
    e.particles = cg.n_cg;
    const double n = static_cast<double>(cg.n_cg);
    const double snapshot = config.run.snapshot_every > 0 ? kSnapshotPerParticle * n : 0.0;
    const double whole_copies = restart ? kRestartPerParticle * n : 0.0;
    if (e.ranks == 1) {
        e.particles_per_rank = cg.n_cg;
        e.bytes_per_rank = kSerialFixed + kSerialPerParticle * n + snapshot + whole_copies;
        return e;
    }
    const long owned = (cg.n_cg + e.ranks - 1) / e.ranks;
    const long first = owned + ghosts(cg, config, e.ranks, 1);  // rank 0: one neighbour
    const long inner = owned + ghosts(cg, config, e.ranks, e.ranks > 2 ? 2 : 1);
    e.particles_per_rank = std::max(first, inner);
    const double rank0 = kParallelFixed + kParallelPerParticle * static_cast<double>(first) +
                         std::max(kGatheredPerParticle * n, snapshot);
    const double other = kParallelFixed + kParallelPerParticle * static_cast<double>(inner);
    e.bytes_per_rank = std::max(rank0, other) + whole_copies;
    return e;
}

}  // namespace tribosph::app
