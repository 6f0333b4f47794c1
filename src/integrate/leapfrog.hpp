#pragma once

#include <vector>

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

/// The staggered step's (SPEC §5) opening, for free particles (fixed ones keep v and x):
/// v^{n+1/2} = v^n + τ_kick a^n, then x^{n+1} = x^n + τ_drift v^{n+1/2}.
void kick_velocity_and_drift(particles::ParticleState& state, const particles::Rates& rates,
                             const particles::ParticleTags& tags, double kick_tau,
                             double drift_tau);

/// The staggered step's kick of the position-like fields after its first pass, for all particles
/// or for free ones only when `evolve_fixed` is false: ρ, S += τ (their rates), S's trace
/// round-off removed (eq. 7 keeps it traceless analytically; every particle), du kept in
/// `du_before` (sized to the particles) and u* = u + τ du.
void kick_state_fields(particles::ParticleState& state, const particles::Rates& rates,
                       const particles::ParticleTags& tags, double tau, bool evolve_fixed,
                       std::vector<double>& du_before);

/// The staggered step's close, once a^{n+1} and du^n are complete:
/// - the rest of the artificial viscosity's heat (eq. 3 with 5): the pass booked it with
///   v^{n+1/2}, while its force acts in the half-kicks about t^{n+1} with v^{n+1} = v^{n+1/2} +
///   dt/2 a^{n+1}; du and du_visc of each free particle gain −dt/2 a_visc·a (the kinetic energy
///   its own viscous force takes with dt/2 a: the sum over the particles is the pairs' missing
///   heat, exactly; fixed particles are not kicked);
/// - u^{n+1} = u* + dt (du^n − du_before), for all particles or for free ones only when
///   `evolve_fixed` is false;
/// - the next step's start bracket (rates.du_start) completed with a^{n+1}: −2 dt a^{n+1}·A for
///   free particles, A the stress part of a^{n+1} (derived.ax_stress, ...; sph::RatePass);
/// - v^{n+1} = v^{n+1/2} + dt/2 a^{n+1} for free particles.
/// With `damping.implicit` the dissipation (10) in a^{n+1}, which add_forces formed from
/// v^{n+1/2}, is first taken at v^{n+1} instead (run.damping = "implicit"):
///   v^{n+1} = (v^{n+1/2} + dt/2 (a_c + γ V_ref)) / (1 + γ dt/2),
///   a^{n+1} = a_c − γ (v^{n+1} − V_ref),
/// a_c the rest of a^{n+1}, V_ref = damping.slider_reference_vx along x on the slider, else 0:
/// the trapezoidal rule for the damping, second order in dt for its work, and a^{n+1} then
/// holds the damping at v^{n+1} for the next step's first half-kick.
struct DampingClose {
    bool implicit = false;
    double gamma = 0.0;                ///< γ_dis [1/s]
    double slider_reference_vx = 0.0;  ///< V_d(t^{n+1}) [m/s]
};
void close_staggered_step(particles::ParticleState& state, particles::Rates& rates,
                          const particles::ParticleTags& tags,
                          const particles::DerivedFields& derived, double dt, bool evolve_fixed,
                          const std::vector<double>& du_before, const DampingClose& damping);

/// Drift: x += τ v for free particles (fixed ones keep x).
void drift(particles::ParticleState& state, const particles::ParticleTags& tags, double tau);

/// Exchanges the kicked fields (v, ρ, u, S) of a and b without copying them.
void swap_kicked_fields(particles::ParticleState& a, particles::ParticleState& b);

/// to = from (every evolved field and the time), the arrays copied by the threads in parallel.
void copy_state(const particles::ParticleState& from, particles::ParticleState& to);

/// Removes the trace round-off from S (eq. 7 keeps it traceless analytically).
void project_traceless(particles::ParticleState& state);

}  // namespace tribosph::integrate
