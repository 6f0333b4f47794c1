#pragma once

#include <cstddef>
#include <vector>

#include "particles/particle_state.hpp"

namespace tribosph::integrate {

class Simulation;

/// The parts of a SimulationCheckpoint (below) by reference: what a checkpoint file is written
/// from, each rank's own arrays (its owned particles and ghosts; the writer takes the owned
/// ones' rows), without a copy.
struct SimulationCheckpointView {
    long steps_done;
    double dt;
    const particles::ParticleState& state;
    const particles::Rates& rates;
    std::size_t contacts;
    const std::vector<double>& list_x;
    const std::vector<double>& list_y;
    const std::vector<double>& list_z;
    double list_kappa_h_max;
    std::size_t neighbour_builds;
    bool start_bracket_known;
};

/// Everything a Simulation carries from one step to the next, so that a run continued from it
/// is bit-identical to one that never stopped (docs/checkpoints.md):
/// - the evolved state (with the time) and the step count;
/// - the rates of the last evaluation: the kick–drift–kick step starts with a half-kick by the
///   rates evaluated at the *predicted* state of the previous step, which re-evaluating them at
///   the final state would not reproduce; the observables read them too;
/// - the Verlet list's origin (positions and κ h_max at its last build): rebuilding the list from
///   these gives the same pairs in the same order and the same rebuild decisions;
/// - the staggered step's start bracket (in the rates, du_start), formed in the step before, and
///   whether it is known (not before the first step, nor after a rewind);
/// - the interface contact count and the number of list builds so far (reported only).
/// The derived fields (h, p, c, σ/ρ²) are recomputed at the first rate evaluation and need not
/// be stored. Whatever is added to Simulation that carries over steps must be added here too
/// (tests/app/test_restart.cpp fails otherwise).
struct SimulationCheckpoint {
    long steps_done = 0;
    double dt = 0;
    particles::ParticleState state;
    particles::Rates rates;
    std::size_t contacts = 0;
    std::vector<double> list_x, list_y, list_z;  ///< positions at the last Verlet-list build
    double list_kappa_h_max = 0;                 ///< κ h_max at that build [m]
    std::size_t neighbour_builds = 0;
    bool start_bracket_known = false;  ///< rates.du_start holds the next step's start bracket

    /// What `sim` carries over steps, in place: this rank's arrays (owned particles and ghosts,
    /// sorted by global id; io::write_checkpoint writes the owned ones).
    static SimulationCheckpointView view_in_place(const Simulation& sim);

    /// Puts the captured state into `sim`, which must be built from the same configuration
    /// (same particles, tags and dt): the arrays hold the rows of the particles `sim` owns, in
    /// global-id order (on one rank the whole model; on several, each rank's rows of the
    /// checkpoint, io::read_checkpoint_rows). Collective. Throws std::invalid_argument naming
    /// what does not match.
    void restore(Simulation& sim) const;

    /// After an instability: puts `sim` back to its last good state and step, with the Verlet
    /// list rebuilt at those positions (the failed step may have built it from non-finite ones)
    /// and the rates re-evaluated there, so that its checkpoint is sound. A run continued from it
    /// is not bit-identical to any run (the rates are those of the state, not of a prediction).
    static void rewind_to_last_good(Simulation& sim);
};

}  // namespace tribosph::integrate
