#pragma once

#include "particles/particle_state.hpp"

namespace tribosph::integrate {

/// Kick: v += τ a for free particles; ρ, u, S += τ (their rates) for all particles, or for free
/// particles only when `evolve_fixed` is false. Part of the kick–drift–kick leapfrog (SPEC §5).
void kick(particles::ParticleState& state, const particles::Rates& rates,
          const particles::ParticleTags& tags, double tau, bool evolve_fixed);

/// Drift: x += τ v for free particles (fixed ones keep x).
void drift(particles::ParticleState& state, const particles::ParticleTags& tags, double tau);

/// Copies the kicked fields (v, ρ, u, S) from `from` into `to`.
void copy_kicked_fields(const particles::ParticleState& from, particles::ParticleState& to);

/// Removes the trace round-off from S (eq. 7 keeps it traceless analytically).
void project_traceless(particles::ParticleState& state);

}  // namespace tribosph::integrate
