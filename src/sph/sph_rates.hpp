#pragma once

#include <vector>

#include "neighbors/verlet_list.hpp"
#include "particles/particle_state.hpp"
#include "sph/mixed_fields.hpp"
#include "sph/sph_model.hpp"

namespace tribosph::sph {

/// Fills h, p, c and σ/ρ² from the state (EOS, smoothing length; eq. 6).
void update_derived_fields(const SphModel& model, const particles::ParticleState& state,
                           const particles::ParticleTags& tags, particles::DerivedFields& derived);

/// Which rates a pass over the pairs evaluates (integrate::Integrator):
/// - all: every rate below (the kick–drift–kick leapfrog, and the initial evaluation);
/// - state: dρ (1) and dS (7)–(9) — the rates of the position-like fields of the staggered
///   scheme, evaluated at the half-step velocity; the rest untouched;
/// - state_and_start_bracket (a run's first staggered step, which no accelerations pass went
///   before): the same and the first half of (3)'s bracket, σ/ρ² of the step's start (the
///   pass's own) at the pair geometry of the step's start, r − dt v_ij, and h^n (the pass's
///   own), into `rates.du_start`;
/// - accelerations: a (2) with (5) at the updated ρ, S, and du, du_visc (3) with the bracket of
///   both half-kicks (`rates.du_start`, σ/ρ² now at r); then, into `rates.du_start`, the next
///   step's first half-kick bracket: σ/ρ² and the kernel gradient of this pass, those of the
///   a^{n+1} that half-kick applies, times v^{n+1/2} + dt a^n (`rates.a` before the pass) for
///   v^{n+3/2}, with a per-particle term 2 dt a^n·A (A: a without the viscosity, into
///   `derived.ax_stress`, ...) of which integrate::close_staggered_step takes 2 dt a^{n+1}·A:
///   the bracket's sum over the particles is then exact; dρ and dS untouched.
enum class RatePass { all, state, state_and_start_bracket, accelerations };

/// The sums of the pair loop, per cluster of the list and field, the 8 members' sums of a field
/// side by side (64-byte aligned): dρ (1), the nine components of the velocity gradient of
/// (8)–(9), a (2), 2 du and 2 du_visc (3). compute_sph_rates sizes it (it keeps its storage
/// from call to call) and writes `rates` from it.
class RateWorkspace {
  public:
    static constexpr std::size_t fields = 15;  // the most of any pass (all)
    /// Room for the sums of `clusters` clusters.
    void resize(std::size_t clusters);
    double* sums() { return sums_; }
    /// The single-precision copies of run.precision = "mixed".
    MixedFields& mixed() { return mixed_; }

  private:
    std::vector<double> storage_;
    double* sums_ = nullptr;
    MixedFields mixed_;
};

/// Evaluates the SPH rates of every owned particle over the half list: continuity (1),
/// momentum (2), energy (3) with artificial viscosity (5), and the deviatoric stress rate (7)
/// from the strain and rotation rates (8)–(9). Overwrites drho, du, du_visc, a (SPH part only)
/// and dS of the owned particles (those of `pass`); zeroes them for ghosts. The accelerations
/// pass also writes the artificial viscosity's part of a into `derived` (ax_visc, ...), the state
/// pass the first half-kick's energy bracket (du_start), which the accelerations pass reads. Each
/// pair of owned particles is computed once and added to both (Newton's third law: the pair terms
/// are antisymmetric, so total momentum is conserved to round-off); a pair with a ghost is computed
/// on both ranks, each adding its own side. One listed cluster is computed against one
/// particle, a member per SIMD lane; the slabs of the list are computed even ones first, then
/// odd ones, each by one thread in its order, so the result is the same bits for any number of
/// threads (not of ranks: a rank boundary changes the order of a sum; it may also differ in the
/// last bits between instruction sets, where the compiler fuses multiply-adds). With
/// `model.mixed_precision` the pair terms are computed in single precision from the copies of
/// `workspace.mixed()` (sph::MixedPairs; the sums in double), under the same ordering rules.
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
