#include "app/memory_estimate.hpp"

#include <algorithm>
#include <cmath>

#include "parallel/grid_choice.hpp"

namespace tribosph::app {
namespace {

constexpr double MiB = 1024.0 * 1024.0;

// Calibration: peak RSS (Maximum resident set size of /usr/bin/time -v) of
//   tribosph run configs/paper/reference-432k.toml --out /tmp/x --force --quiet --set run.steps=2
// (with --set model.n_l=3000 / 1000 / 500 for 16k / 432k / 3 456k particles; 2 OpenMP threads,
// GCC 12, 2026-12-23: the staggered integrator, the Newton-3 pair loop with packed list
// entries). One rank:
//   N          measured     estimate    (fixed 19.5 MiB + 840 B per particle)
//   16 000     31.2 MiB     32.3 MiB    +3.5 %
//   432 000    362.5 MiB    365.6 MiB   +0.9 %
//   3 456 000  2 781.5 MiB  2 788.1 MiB +0.2 %
// (On 2026-12-15, before the fields the staggered scheme has added since and the packed
// entries, 32.1, 363.7 and 2 676.7 MiB: the model then needed less than these constants, which
// were not lowered, and now fills them at 3 456k.)
constexpr double kSerialFixed = 19.5 * MiB;
constexpr double kSerialPerParticle = 840.0;

// Several ranks (bench/rank_memory.sh P ... --set run.threads=1: each rank's VmHWM at its end,
// the end-of-run checkpoint included; the largest rank; the estimate's particles are the largest
// block of each body with its halo in the grid the run chose, largest_rank_particles;
// 2026-12-23):
//   N, P        estimate's particles   measured    estimate
//   16k, 2      9 200                  35.6 MiB    38.5 MiB   +8.1 %
//   16k, 3      7 800                  34.9 MiB    37.2 MiB   +6.6 %
//   432k, 2     226 800                210.3 MiB   239.8 MiB  +14.0 %
//   432k, 3     165 600                167.1 MiB   183.2 MiB  +9.6 %
//   432k, 8     71 280                 95.6 MiB    95.9 MiB   +0.3 %
//   3 456k, 4   929 340                790.3 MiB   889.7 MiB  +12.6 %
//   3 456k, 8   498 960                457.6 MiB   491.6 MiB  +7.4 %
// with fixed 30.0 MiB (MPI and MPI-IO) + 970 B per owned or ghost particle, the smallest per
// particle that keeps every estimate at or above its measurement (922 B until 2026-12-22, when
// 432k on 8 ranks measured 94.6 MiB with the binary before the packed entries, 95.6 with them).
// No rank holds the whole model: checkpoints (in these peaks) and snapshots are written by every
// rank from its own arrays through buffers of 2^16 rows; a snapshot every step added 3.0 MiB
// (432k, one rank, 2026-12-15) and 3.9 MiB (3 ranks), taken as 4 MiB.
constexpr double kParallelFixed = 30.0 * MiB;
constexpr double kParallelPerParticle = 970.0;
constexpr double kSnapshotBuffers = 4.0 * MiB;

// A restart holds the checkpoint rows it read (each rank its own) and, until they are in place,
// the model it built: 432k, one rank, 503.8 MiB (2026-12-23; 487.6 on 2026-12-15), 340 B per
// particle above the estimate of a new run; several ranks, per owned particle of the largest
// rank: 3 ranks 257.4 MiB, 8 ranks 131.9 MiB (2026-12-23; 257.1 and 122.5 on 2026-12-15), 710 B
// over the estimate of a new run (the 8 ranks' need; 3 ranks are then 9 % above).
constexpr double kSerialRestartPerParticle = 340.0;
constexpr double kParallelRestartPerOwned = 710.0;

// run.precision = "mixed" keeps single-precision copies of the fields its pair passes read
// (sph::MixedFields: 20 floats per particle and a cluster origin of 9 doubles per 8): 432k, one
// rank, 363.1 → 400.2 MiB peak (2026-12-25, the command above with --set run.steps=2), 90 B
// per particle, owned or ghost.
constexpr double kMixedPerParticle = 90.0;

/// The most particles, owned and ghosts, of one rank: its block of each body in the grid that
/// the run chooses (parallel::choose_grid, as Simulation does), the two largest blocks added.
long largest_rank_particles(const model::CgModel& cg, const config::Config& config, int ranks) {
    const double radius = (config.sph.cutoff_h + config.neighbors.skin_h) * cg.h0_max_m;
    const auto halo = [&](const model::BodyModel& b) {
        return static_cast<long>(std::floor(radius / b.a_cg_m));
    };
    const parallel::PeriodicAxes box{config.model.periodic_x, config.model.periodic_y};
    const auto shapes =
        parallel::choose_grid(cg, ranks, radius, config.parallel.decomposition, box);
    using particles::Body;
    return parallel::largest_block_with_halo(cg.substrate, shapes[0], halo(cg.substrate),
                                             parallel::body_periodicity(cg, Body::substrate, box)) +
           parallel::largest_block_with_halo(cg.slider, shapes[1], halo(cg.slider),
                                             parallel::body_periodicity(cg, Body::slider, box));
}

}  // namespace

MemoryEstimate estimate_memory(const model::CgModel& cg, const config::Config& config, int ranks,
                               bool restart) {
    MemoryEstimate e;
    e.ranks = std::max(ranks, 1);
    e.particles = cg.n_cg;
    const double n = static_cast<double>(cg.n_cg);
    const double snapshot = config.run.snapshot_every > 0 ? kSnapshotBuffers : 0.0;
    const double mixed = config.run.precision == "mixed" ? kMixedPerParticle : 0.0;
    if (e.ranks == 1) {
        e.particles_per_rank = cg.n_cg;
        e.bytes_per_rank = kSerialFixed + (kSerialPerParticle + mixed) * n + snapshot +
                           (restart ? kSerialRestartPerParticle * n : 0.0);
        return e;
    }
    const long owned = (cg.n_cg + e.ranks - 1) / e.ranks;
    e.particles_per_rank = largest_rank_particles(cg, config, e.ranks);
    e.bytes_per_rank = kParallelFixed +
                       (kParallelPerParticle + mixed) * static_cast<double>(e.particles_per_rank) +
                       snapshot +
                       (restart ? kParallelRestartPerOwned * static_cast<double>(owned) : 0.0);
    return e;
}

}  // namespace tribosph::app
