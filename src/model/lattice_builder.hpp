#pragma once

#include "model/cg_model.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::model {

/// Places the CG particles on their simple-cubic lattices (SPEC §2): substrate cells at
/// ((i+½)a, (j+½)a, (k+½)a), the slider's lowest layer `gap_a_cg` a above the substrate's highest
/// layer, shifted by slider_x_offset in x. Tags bodies, layers and the fixed bottom layers once.
/// Substrate particles come first, then the slider's; each body's in Morton order of its cells.
/// Velocities, density, energy and stress are set by the caller (integrate::Simulation).
void build_lattice(const CgModel& cg, const ModelParams& params, particles::ParticleState& state,
                   particles::ParticleTags& tags);

/// Sets the layer index lists of `tags` (slider_bottom, substrate_top, slider_top) to its owned
/// particles of those layers, in ascending index order.
void list_layers(const CgModel& cg, particles::ParticleTags& tags);

}  // namespace tribosph::model
