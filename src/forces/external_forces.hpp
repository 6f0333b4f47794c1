#pragma once

#include "forces/force_model.hpp"
#include "parallel/communicator.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::forces {

/// Adds to the accelerations, for every particle, (F_dis + F_spr + F_load + F_int)/m:
/// dissipation (10) on all particles (V_dis of the slider: the drive velocity V_d(t)), the PT
/// spring (11) on slider particles with the anchor moved by D(t) (V t without a ramp), the normal
/// load L spread evenly (−z), and the interface force (12) already in rates.f*_int. Fixed particles
/// get no acceleration at all (position and velocity are held).
void add_external_accelerations(const ForceModel& model, const particles::ParticleState& state,
                                const particles::ParticleTags& tags, particles::Rates& rates);

/// Sets which particles carry the normal load and how many they are (model.loaded_count) from
/// the tags of each rank's owned particles (the whole model on one rank). Collective.
void distribute_load(ForceModel& model, const particles::ParticleTags& owned,
                     const parallel::Communicator& comm = parallel::Communicator::serial());

/// Eq. (11) on slider particle i along the axes of drive.spring_axes (none along the others).
inline Vec3 drive_spring_force(const ForceModel& m, double drive_offset,
                               const particles::ParticleTags& tags,
                               const particles::ParticleState& s, std::size_t i) {
    const Vec3 f = pt_spring_force(m.K, drive_offset, tags.x0[i], tags.y0[i], tags.z0[i], s.x[i],
                                   s.y[i], s.z[i]);
    return {f[0] * m.spring_axes[0], f[1] * m.spring_axes[1], f[2] * m.spring_axes[2]};
}

/// Whether particle i carries a share of the load (after distribute_load).
inline bool carries_load(const ForceModel& m, const particles::ParticleTags& tags, std::size_t i) {
    return tags.is_slider(i) && (!m.load_on_top_layer || tags.layer[i] == m.slider_top_layer);
}

/// The load on each loaded particle [N].
inline double load_per_particle(const ForceModel& m) {
    return m.loaded_count > 0 ? m.load / static_cast<double>(m.loaded_count) : 0.0;
}

}  // namespace tribosph::forces
