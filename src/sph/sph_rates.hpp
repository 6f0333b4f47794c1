#pragma once

#include "neighbors/verlet_list.hpp"
#include "particles/particle_state.hpp"
#include "sph/sph_model.hpp"

namespace tribosph::sph {

/// Fills h, p, c and σ/ρ² from the state (EOS, smoothing length; eq. 6). With `step_mean`, the
/// σ/ρ² the fields held before (the step's start) is averaged with the new one into m*, the
/// energy bracket of the staggered scheme's accelerations pass.
void update_derived_fields(const SphModel& model, const particles::ParticleState& state,
                           const particles::ParticleTags& tags, particles::DerivedFields& derived,
                           bool step_mean = false);

/// Which rates a pass over the pairs evaluates (integrate::Integrator):
/// - all: every rate below (the kick–drift–kick leapfrog, and the initial evaluation);
/// - state: dρ (1) and dS (7)–(9) — the rates of the position-like fields of the staggered
///   scheme, evaluated at the half-step velocity; the rest untouched;
/// - accelerations: a (2) with (5) at the updated ρ, S, and du, du_visc (3) with the step-mean
///   bracket (derived m*, update_derived_fields with step_mean); dρ and dS untouched.
enum class RatePass { all, state, accelerations };

/// Evaluates the SPH rates of every particle over its neighbour list: continuity (1),
/// momentum (2), energy (3) with artificial viscosity (5), and the deviatoric stress rate (7)
/// from the strain and rotation rates (8)–(9). Overwrites drho, du, du_visc, a (SPH part only)
/// and dS of the owned particles (those of `pass`); zeroes them for ghosts. The members of a
/// cluster are computed together, one per SIMD lane; each particle's sum runs over its cluster's
/// list in ascending global id, with exact zeros from pairs beyond the cutoff, so the result does
/// not depend on the number of threads or ranks (it may differ in the last bits between instruction
/// sets, where the compiler fuses multiply-adds). Pair terms are antisymmetric, so total momentum
/// is conserved to round-off.
void compute_sph_rates(const SphModel& model, const particles::ParticleState& state,
                       const particles::ParticleTags& tags, const particles::DerivedFields& derived,
                       const neighbors::VerletList& list, particles::Rates& rates,
                       RatePass pass = RatePass::all);

}  // namespace tribosph::sph
