#pragma once

#include <vector>

#include "neighbors/verlet_list.hpp"
#include "particles/particle_state.hpp"
#include "sph/sph_model.hpp"

namespace tribosph::sph {

/// Fills h, p, c and σ/ρ² from the state (EOS, smoothing length; eq. 6). With
/// `keep_step_start`, the σ/ρ² and h the fields held before (the step's start) are kept first in
/// m* and h_start, the first half of the energy bracket of the staggered scheme's accelerations
/// pass.
void update_derived_fields(const SphModel& model, const particles::ParticleState& state,
                           const particles::ParticleTags& tags, particles::DerivedFields& derived,
                           bool keep_step_start = false);

/// Which rates a pass over the pairs evaluates (integrate::Integrator):
/// - all: every rate below (the kick–drift–kick leapfrog, and the initial evaluation);
/// - state: dρ (1) and dS (7)–(9) — the rates of the position-like fields of the staggered
///   scheme, evaluated at the half-step velocity; the rest untouched;
/// - accelerations: a (2) with (5) at the updated ρ, S, and du, du_visc (3) with the step-mean
///   bracket of both half-kicks (σ/ρ² at the step's start, m* and h_start of
///   update_derived_fields with keep_step_start, at the pair geometry r − dt v_ij, and σ/ρ² now);
///   dρ and dS untouched.
enum class RatePass { all, state, accelerations };

/// The sums of the pair loop, per cluster of the list and field, the 8 members' sums of a field
/// side by side (64-byte aligned): dρ (1), the nine components of the velocity gradient of
/// (8)–(9), a (2), 2 du and 2 du_visc (3). compute_sph_rates sizes it (it keeps its storage
/// from call to call) and writes `rates` from it.
class RateWorkspace {
  public:
    static constexpr std::size_t fields = 15;
    /// Room for the sums of `clusters` clusters.
    void resize(std::size_t clusters);
    double* sums() { return sums_; }

  private:
    std::vector<double> storage_;
    double* sums_ = nullptr;
};

/// Evaluates the SPH rates of every owned particle over the half list: continuity (1),
/// momentum (2), energy (3) with artificial viscosity (5), and the deviatoric stress rate (7)
/// from the strain and rotation rates (8)–(9). Overwrites drho, du, du_visc, a (SPH part only)
/// and dS of the owned particles (those of `pass`); zeroes them for ghosts. The accelerations
/// pass also writes the artificial viscosity's part of a into `derived` (ax_visc, ...). Each pair
/// of owned particles is computed once and added to both (Newton's third law: the pair terms are
/// antisymmetric, so total momentum is conserved to round-off); a pair with a ghost is computed
/// on both ranks, each adding its own side. One listed cluster is computed against one
/// particle, a member per SIMD lane; the slabs of the list are computed even ones first, then
/// odd ones, each by one thread in its order, so the result is the same bits for any number of
/// threads (not of ranks: a rank boundary changes the order of a sum; it may also differ in the
/// last bits between instruction sets, where the compiler fuses multiply-adds).
void compute_sph_rates(const SphModel& model, const particles::ParticleState& state,
                       const particles::ParticleTags& tags, particles::DerivedFields& derived,
                       const neighbors::VerletList& list, particles::Rates& rates, RatePass pass,
                       RateWorkspace& workspace, double step_dt);

/// The same with a workspace of its own (allocated per call).
void compute_sph_rates(const SphModel& model, const particles::ParticleState& state,
                       const particles::ParticleTags& tags, particles::DerivedFields& derived,
                       const neighbors::VerletList& list, particles::Rates& rates,
                       RatePass pass = RatePass::all);

}  // namespace tribosph::sph
