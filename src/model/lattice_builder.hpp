#pragma once

#include <array>
#include <cstddef>

#include "model/cg_model.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::model {

/// A block of one body's lattice cells: columns i in [i_lo, i_hi), j in [j_lo, j_hi), every k.
struct CellBlock {
    long i_lo = 0, i_hi = 0, j_lo = 0, j_hi = 0;
    bool empty() const { return i_lo >= i_hi || j_lo >= j_hi; }
};

/// The cells of the model one rank builds: a block of each body (index 0 substrate, 1 slider,
/// as particles::Body). A turned body's particles belong to the block's columns where their
/// position lies (the column floor(x / a_CG), floor(y / a_CG) of the block's own grid).
struct LatticePart {
    std::array<CellBlock, 2> block;
    /// Every cell of both bodies.
    static LatticePart whole(const CgModel& cg);
    /// Particles in the part.
    std::size_t count(const CgModel& cg) const;
};

/// Places the CG particles of `part` on their simple-cubic lattices (SPEC §2), each body with its
/// own a_CG and M_CG: substrate cells at ((i+½)a, (j+½)a, (k+½)a), the slider's lowest layer
/// `gap_a_cg` times the mean of the two a_CG above the substrate's highest layer, shifted by
/// slider_x_offset in x; a turned slider's layers are its TurnedLayer. Tags bodies, layers and the
/// fixed bottom layers once. The global ids are those of the whole model, whatever the part:
/// substrate particles first, then the slider's, each body's in Morton order of its cells (a
/// turned body: of its turned lattice indices); the part's particles come in ascending global
/// id, every one owned. Only the part is ever held (the ids come from the lattice's index
/// arithmetic, not from a list of the whole model; a turned slider's are ranked over its own
/// particles, which every rank enumerates once). Velocities, density, energy and stress are set
/// by the caller (integrate::Simulation).
void build_lattice(const CgModel& cg, const ModelParams& params, const LatticePart& part,
                   particles::ParticleState& state, particles::ParticleTags& tags);

/// Sets the layer index lists of `tags` (slider_bottom, substrate_top, slider_top) to its owned
/// particles of those layers, in ascending index order.
void list_layers(const CgModel& cg, particles::ParticleTags& tags);

}  // namespace tribosph::model
