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
// GCC 12, 2026-12-15, the staggered integrator and Newton-3 pair loop of issue 13). One rank:
//   N          measured     estimate    (fixed 19.5 MiB + 840 B per particle)
//   16 000     32.1 MiB     32.3 MiB    +0.8 %
//   432 000    363.7 MiB    365.6 MiB   +0.5 %
//   3 456 000  2 676.7 MiB  2 788.1 MiB +4.2 %
// (16k and 432k measured again on 2026-12-22, after the staggered scheme began to keep h at the
// step's start and the predicted velocity, h_start and v_next (since replaced by the viscous
// acceleration a_visc, the same three fields): 30.4 and 349.3 MiB before;
// 3 456k from 2026-12-15, before them. Since the state pass books the first half-kick's energy
// bracket itself (2026-12-22: one field, du_start, for σ/ρ² and h of the step's start, seven
// fields) the model needs 48 B per particle less — 16k 30.6 MiB, 432k 343.0 MiB — and these
// constants, not lowered until the larger cases are measured again, sit that much above it.
// Since the accelerations pass forms the next step's start bracket (2026-12-22, later: the
// stress part of a, three fields, kept for the step's close) it needs 24 B per particle more:
// 16k 32.0 MiB, 432k 353.7 MiB, still within the constants.)
constexpr double kSerialFixed = 19.5 * MiB;
constexpr double kSerialPerParticle = 840.0;

// Several ranks (bench/rank_memory.sh P ... --set run.threads=1: each rank's VmHWM at its end,
// the end-of-run checkpoint included; the largest rank; the estimate's particles are the largest
// block of each body with its halo in the grid the run chose, largest_rank_particles):
//   N, P        estimate's particles   measured    estimate
//   16k, 2      9 200                  33.1 MiB    37.8 MiB   +14.2 %
//   16k, 3      7 800                  34.6 MiB    36.6 MiB   +5.8 %
//   432k, 2     226 800                202.9 MiB   222.5 MiB  +9.7 %
//   432k, 3     165 600                161.3 MiB   170.6 MiB  +5.7 %
//   432k, 8     71 280                 90.3 MiB    90.5 MiB   +0.2 %
//   3 456k, 4   929 340                763.6 MiB   818.8 MiB  +7.2 %
//   3 456k, 8   498 960                435.5 MiB   453.5 MiB  +4.1 %
// with fixed 30.0 MiB (MPI and MPI-IO) + 890 B per owned or ghost particle, the smallest per
// particle that kept every estimate at or above its measurement, + 32 B for h_start and v_next (now
// a_visc) (2026-12-22; these were not measured again). No rank holds the whole model: checkpoints
// (in these peaks) and snapshots are written by every rank from its own arrays through buffers of
// 2^16 rows; a snapshot every step added 3.0 MiB (432k, one rank: 352.3 MiB) and 3.9 MiB (3 ranks:
// 165.2 MiB), taken as 4 MiB.
constexpr double kParallelFixed = 30.0 * MiB;
constexpr double kParallelPerParticle = 922.0;
constexpr double kSnapshotBuffers = 4.0 * MiB;

// A restart holds the checkpoint rows it read (each rank its own) and, until they are in place,
// the model it built: 432k, one rank, 487.6 MiB, 336 B per particle above the new run (taken
// as 340); several ranks, per owned particle of the largest rank: 3 ranks 257.1 MiB (+670 B
// over the estimate of a new run), 8 ranks 122.5 MiB (+610 B); taken as 670.
constexpr double kSerialRestartPerParticle = 340.0;
constexpr double kParallelRestartPerOwned = 670.0;

/// The most particles, owned and ghosts, of one rank: its block of each body in the grid that
/// the run chooses (parallel::choose_grid, as Simulation does), the two largest blocks added.
long largest_rank_particles(const model::CgModel& cg, const config::Config& config, int ranks) {
    const double radius = (config.sph.cutoff_h + config.neighbors.skin_h) * cg.h0_m;
    const long halo = static_cast<long>(std::floor(radius / cg.a_cg_m));
    const parallel::PeriodicAxes box{config.model.periodic_x, config.model.periodic_y};
    const auto shapes =
        parallel::choose_grid(cg, ranks, radius, config.parallel.decomposition, box);
    using particles::Body;
    return parallel::largest_block_with_halo(cg.substrate, shapes[0], halo,
                                             parallel::body_periodicity(cg, Body::substrate, box)) +
           parallel::largest_block_with_halo(cg.slider, shapes[1], halo,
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
    if (e.ranks == 1) {
        e.particles_per_rank = cg.n_cg;
        e.bytes_per_rank = kSerialFixed + kSerialPerParticle * n + snapshot +
                           (restart ? kSerialRestartPerParticle * n : 0.0);
        return e;
    }
    const long owned = (cg.n_cg + e.ranks - 1) / e.ranks;
    e.particles_per_rank = largest_rank_particles(cg, config, e.ranks);
    e.bytes_per_rank = kParallelFixed +
                       kParallelPerParticle * static_cast<double>(e.particles_per_rank) + snapshot +
                       (restart ? kParallelRestartPerOwned * static_cast<double>(owned) : 0.0);
    return e;
}

}  // namespace tribosph::app
