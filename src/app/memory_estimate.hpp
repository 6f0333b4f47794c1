#pragma once

#include "config/config.hpp"
#include "model/cg_model.hpp"

namespace tribosph::app {

/// The peak resident memory a run is expected to take on its largest rank (docs/mpi.md: Memory).
struct MemoryEstimate {
    int ranks = 1;
    long particles = 0;           ///< N, the whole model
    long particles_per_rank = 0;  ///< owned and ghost particles of the rank with the most
    double bytes_per_rank = 0;    ///< the largest rank's peak
};

/// The peak resident memory of `tribosph run` (a new run, or `restart`) of the model `cg` of
/// `config` on `ranks` MPI ranks, from a model calibrated against measured peaks (the constants
/// and their measurements are in memory_estimate.cpp):
///   fixed + per_particle × (owned + ghost particles of the largest rank: the largest block of
///   each body with its halo in the grid parallel::choose_grid picks for the run)
///   + with snapshots (run.snapshot_every > 0), the writer's buffers
///   + on a restart, the checkpoint rows the rank read (per owned particle).
/// No rank holds the whole model (checkpoints and snapshots are written by every rank from its
/// own arrays), so the estimate falls with the rank count down to the ghosts and the fixed part.
/// It is within a few per cent above the measured peaks on several ranks (none below; 14 % for
/// the smallest model on 2 ranks); the thread count and the rank layout on the machines are not
/// in it.
MemoryEstimate estimate_memory(const model::CgModel& cg, const config::Config& config, int ranks,
                               bool restart);

}  // namespace tribosph::app
