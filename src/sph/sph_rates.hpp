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
/// and dS. Each particle's sum is one vectorised reduction over its own list, whose order is
/// fixed for a given binary and CPU, so the result does not depend on the number of threads
/// (it may differ in the last bits between CPUs with different vector widths). Pair terms are
/// antisymmetric, so total momentum is conserved to round-off.
void compute_sph_rates(const SphModel& model, const particles::ParticleState& state,
                       const particles::ParticleTags& tags, const particles::DerivedFields& derived,
                       const neighbors::VerletList& list, particles::Rates& rates);

}  // namespace tribosph::sph
