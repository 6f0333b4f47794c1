#pragma once

#include "neighbors/verlet_list.hpp"
#include "particles/particle_state.hpp"
#include "sph/sph_model.hpp"

namespace tribosph::sph {

/// Fills h, p, c and σ/ρ² from the state (EOS, smoothing length; eq. 6).
void update_derived_fields(const SphModel& model, const particles::ParticleState& state,
                           const particles::ParticleTags& tags, particles::DerivedFields& derived);

/// Evaluates the SPH rates of every particle over its neighbour list: continuity (1),
/// momentum (2), energy (3) with artificial viscosity (5), and the deviatoric stress rate (7)
/// from the strain and rotation rates (8)–(9). Overwrites drho, du, du_visc, a (SPH part only)
/// and dS of the owned particles; zeroes them for ghosts. The members of a cluster are computed
/// together, one per SIMD lane; each particle's sum runs over its cluster's list in ascending
/// global id, with exact zeros from pairs beyond the cutoff, so the result does not depend on
/// the number of threads or ranks (it may differ in the last bits between instruction sets,
/// where the compiler fuses multiply-adds). Pair terms are antisymmetric, so total momentum is
/// conserved to round-off.
void compute_sph_rates(const SphModel& model, const particles::ParticleState& state,
                       const particles::ParticleTags& tags, const particles::DerivedFields& derived,
                       const neighbors::VerletList& list, particles::Rates& rates);

}  // namespace tribosph::sph
