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

/// The rest of the artificial viscosity's heat (eq. 3 with 5) in the staggered step, once a^{n+1}
/// is complete: the pass booked it with v^{n+1/2}, while its force acts in the half-kicks about
/// t^{n+1} with v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}; du and du_visc of each free particle gain
/// −dt/2 a_visc·a (the kinetic energy its own viscous force takes with dt/2 a: the sum over the
/// particles is the pairs' missing heat, exactly; fixed particles are not kicked).
void complete_viscous_heat(particles::Rates& rates, const particles::ParticleTags& tags,
                           const particles::DerivedFields& derived, double dt);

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
