#pragma once

#include <cstddef>

#include "forces/force_model.hpp"
#include "parallel/communicator.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::analysis {

/// What the time series records at one instant. Read-only observer of the state.
///
/// Sign conventions: F_fri (13) is the x-component (sliding direction) and F_nor (14) the
/// z-component (up) of the force that the PT springs (11) and interface springs (12) exert on
/// the slider's lowest layer; μ_cof = F_fri / F_nor (15).
struct Observables {
    double F_fri = 0, F_fri_spring = 0, F_fri_interface = 0;  ///< eq. (13) and its two terms [N]
    double F_nor = 0, F_nor_spring = 0, F_nor_interface = 0;  ///< eq. (14) and its two terms [N]
    double cof = 0;                                           ///< eq. (15)
    double bottom_vx = 0;  ///< mean x-velocity of the slider's lowest layer [m/s]
    /// The slider's surface particles with at least one interface spring (12): those with a
    /// non-zero interface force (a pair in range pushes with k (h − r) > 0).
    double contact_particles = 0;
    double kinetic = 0;   ///< Σ ½ m v² [J]
    double internal = 0;  ///< Σ m u [J]
    double spring = 0;    ///< PT spring energy Σ ½ K |x0 + D(t) − x|² [J], D(t) = ∫ V_d
    // Powers [W] for the energy budget (SPEC §6)
    double power_drive = 0;        ///< work rate of the moving spring anchors: V_d(t) Σ F_spr^x
    double power_dissipation = 0;  ///< Σ F_dis · v, eq. (10)
    double power_load = 0;         ///< Σ F_load · v
    double power_interface = 0;    ///< Σ F_int · v, eq. (12)
    double power_viscosity = 0;    ///< Σ m du_visc/dt, artificial-viscosity heating
};

/// Evaluates the observables of the current state (interface forces and du_visc from `rates`,
/// as evaluated for this state) over the owned particles, summed over the ranks of `comm`
/// (collective). Serial sums: independent of the thread count.
Observables observe(const forces::ForceModel& model, const particles::ParticleState& state,
                    const particles::ParticleTags& tags, const particles::Rates& rates,
                    const parallel::Communicator& comm = parallel::Communicator::serial());

}  // namespace tribosph::analysis
