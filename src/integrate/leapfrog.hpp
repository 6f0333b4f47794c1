#pragma once

#include "particles/particle_state.hpp"

namespace tribosph::integrate {

// The updates of the time integrators (integrate::Simulation::step): kicks of the velocity and
// of the position-like fields ρ, u, S by their rates, and the drift of the positions.

/// Kick: v += τ a for free particles; ρ, u, S += τ (their rates) for all particles, or for free
/// particles only when `evolve_fixed` is false. Part of the kick–drift–kick leapfrog (SPEC §5).
void kick(particles::ParticleState& state, const particles::Rates& rates,
          const particles::ParticleTags& tags, double tau, bool evolve_fixed);

/// The kick of `from` written into `to` (its v, ρ, u, S; positions untouched), `from` unchanged:
/// the same numbers as copying and kicking, in one pass. `to`'s kicked fields are sized to
/// `from`'s.
void kick_into(const particles::ParticleState& from, const particles::Rates& rates,
               const particles::ParticleTags& tags, double tau, bool evolve_fixed,
               particles::ParticleState& to);

/// Velocity kick of the staggered scheme: v += τ a for free particles (fixed ones keep v).
void kick_velocity(particles::ParticleState& state, const particles::Rates& rates,
                   const particles::ParticleTags& tags, double tau);

/// The velocity the staggered scheme's next half-kick will give, v + τ a, into `derived`'s
/// v_next (fixed particles keep v; ghosts get what this rank holds of their rates, so their
/// owners' values must be copied in after).
void predict_velocity(const particles::ParticleState& state, const particles::Rates& rates,
                      const particles::ParticleTags& tags, double tau,
                      particles::DerivedFields& derived);

/// Kicks of the staggered scheme's position-like fields, for all particles or for free ones only
/// when `evolve_fixed` is false: ρ, S += τ (their rates); u += τ du.
void kick_density_and_stress(particles::ParticleState& state, const particles::Rates& rates,
                             const particles::ParticleTags& tags, double tau, bool evolve_fixed);
void kick_internal_energy(particles::ParticleState& state, const particles::Rates& rates,
                          const particles::ParticleTags& tags, double tau, bool evolve_fixed);

/// Drift: x += τ v for free particles (fixed ones keep x).
void drift(particles::ParticleState& state, const particles::ParticleTags& tags, double tau);

/// Exchanges the kicked fields (v, ρ, u, S) of a and b without copying them.
void swap_kicked_fields(particles::ParticleState& a, particles::ParticleState& b);

/// to = from (every evolved field and the time), the arrays copied by the threads in parallel.
void copy_state(const particles::ParticleState& from, particles::ParticleState& to);

/// Removes the trace round-off from S (eq. 7 keeps it traceless analytically).
void project_traceless(particles::ParticleState& state);

}  // namespace tribosph::integrate
