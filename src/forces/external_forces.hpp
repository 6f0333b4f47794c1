#pragma once

#include "forces/force_model.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::forces {

/// Adds to the accelerations, for every particle, (F_dis + F_spr + F_load + F_int)/m:
/// dissipation (10) on all particles, the PT spring (11) on slider particles with the anchor
/// moved by V t, the normal load L spread evenly (−z), and the interface force (12) already in
/// rates.f*_int. Fixed particles get no acceleration at all (position and velocity are held).
void add_external_accelerations(const ForceModel& model, const particles::ParticleState& state,
                                const particles::ParticleTags& tags, particles::Rates& rates);

/// Number of particles that carry the normal load.
std::size_t loaded_particle_count(const ForceModel& model, const particles::ParticleTags& tags);

/// Whether particle i carries a share of the load.
inline bool carries_load(const ForceModel& m, const particles::ParticleTags& tags, std::size_t i) {
    return tags.is_slider(i) &&
           (!m.load_on_top_layer || tags.layer[i] == tags.layer[tags.slider_top.front()]);
}

}  // namespace tribosph::forces
