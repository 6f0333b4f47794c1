#pragma once

#include <optional>
#include <string>

#include "analysis/energy_ledger.hpp"
#include "analysis/observables.hpp"
#include "config/config.hpp"
#include "forces/force_model.hpp"
#include "forces/interface_springs.hpp"
#include "model/cg_model.hpp"
#include "neighbors/verlet_list.hpp"
#include "parallel/communicator.hpp"
#include "parallel/decomposition.hpp"
#include "particles/particle_state.hpp"
#include "sph/sph_model.hpp"
#include "sph/sph_rates.hpp"

namespace tribosph::integrate {

/// The time integrators of run.integrator (SPEC §5).
enum class Integrator {
    /// Kick–drift–kick leapfrog with a predicted full step: half-kick v, ρ, u, S with the
    /// current rates; drift x; predict the full-step v, ρ, u, S; evaluate all rates there;
    /// second half-kick from the half-step values. One pair pass per step.
    kdk,
    /// Störmer–Verlet with ρ, S (and u) as position-like fields: half-kick v with the
    /// accelerations of S^n; drift x; ρ, S advanced by dt from the rates at the half-step
    /// velocity; the accelerations at the new ρ, S, and the energy rate with the stress
    /// averaged over the step; u advanced by dt; second half-kick of v. Two pair passes per
    /// step, the first without stresses or viscosity.
    staggered
};

/// Owns the particle state and advances it by one of the Integrator schemes.
///
/// With a communicator of several ranks, each Simulation holds its rank's part of the model
/// (parallel::Decomposition: owned particles and ghosts, sorted by global id); state(), tags(),
/// derived() and rates() are then that part, while observe(), check_stability() and courant()
/// are of the whole model and collective (every rank must call them).
class Simulation {
  public:
    /// Builds the CG model and this rank's part of the lattice (the particles it owns; their
    /// ghosts come from their owners), sets the initial state (SPEC §2, §4) and evaluates the
    /// rates at t = 0. Throws config::ConfigError for a geometry that does not fit.
    explicit Simulation(const config::Config& config,
                        parallel::Communicator comm = parallel::Communicator::serial());

    /// One time step of the run's integrator. The state before it is kept as the last good
    /// state.
    void step();
    Integrator integrator() const { return integrator_; }

    /// Replaces the evolved state with `whole` (every particle of the model, by global id) and
    /// re-evaluates the rates there, e.g. to impose an initial condition or to continue from a
    /// saved state after `steps_done` steps.
    void restore(const particles::ParticleState& whole, long steps_done);

    /// Empty if the state is sound; otherwise what went wrong (SPEC §5 instability bounds),
    /// naming the particle of lowest global id at fault. Collective.
    std::optional<std::string> check_stability() const;
    /// With drive.spring_axes leaving z out: why the contact no longer holds the slider (it has
    /// left the substrate: no interface spring, and its face more than run.max_flight_a_cg
    /// beyond the springs' range; or its surface sank below the substrate's); nullopt otherwise
    /// (a hop within that height, the load bringing it back, is part of the motion).
    /// Collective.
    std::optional<std::string> contact_problem() const;

    /// Current observables (eqs. 13–15, energies, powers) of the whole model. Collective.
    analysis::Observables observe() const;

    const model::CgModel& cg() const { return cg_; }
    const parallel::Communicator& comm() const { return decomposition_.comm(); }
    const parallel::Decomposition& decomposition() const { return decomposition_; }
    // This rank's particles (owned and ghosts):
    const particles::ParticleState& state() const { return state_; }
    const particles::ParticleState& last_good_state() const { return last_good_; }
    const particles::ParticleTags& tags() const { return tags_; }
    const particles::DerivedFields& derived() const { return derived_; }
    const particles::Rates& rates() const { return rates_; }

    const sph::SphModel& sph_model() const { return sph_; }
    const forces::ForceModel& force_model() const { return forces_; }

    double dt() const { return dt_; }
    /// dt that run.dt_ps = "auto" gives (integrate::choose_time_step).
    double auto_dt() const { return auto_dt_; }
    /// Courant number of dt against the present state's waves: c_max dt / min h, c_max the
    /// largest longitudinal speed sqrt(c_i² + 4μ/(3ρ_i)). Collective.
    double courant() const;
    long steps_done() const { return steps_done_; }
    std::size_t contacts() const { return contacts_; }
    /// Verlet-list builds since t = 0 (carried over a restart).
    std::size_t neighbour_rebuilds() const {
        return builds_restored_ + (list_.builds() - builds_at_restore_);
    }
    /// Entries of this rank's neighbour lists.
    std::size_t neighbour_entries() const { return list_.total_entries(); }

  private:
    friend struct SimulationCheckpoint;  // captures and restores the state below (exact restart)

    /// Brings the ghosts up to date, then evaluates the rates (rebuilding the neighbour list,
    /// and with it the decomposition, when needed or when `force_rebuild`).
    void evaluate_rates(bool force_rebuild = false);
    /// What precedes a pass over the pairs: the ghosts updated, the derived fields (unless
    /// `derived_current`: those the pass reads are those of the state), the neighbour list
    /// checked (rebuilt when needed or when `force_rebuild`, the derived fields with it).
    void prepare_pair_pass(bool force_rebuild, bool derived_current = false);
    /// Zeroes the state rates of the fixed particles that `pass` wrote, unless
    /// model.fixed_layers_evolve_state.
    void hold_fixed_layers_state(sph::RatePass pass);
    /// The interface springs (12) and the external forces (10), (11) and the load.
    void add_forces();
    void step_kdk();
    void step_staggered();
    /// Redistributes the particles at the current positions and rebuilds the Verlet list.
    void rebuild_neighbourhood(double kappa_h_max);
    /// After the decomposition changed this rank's particles: the layer lists and array sizes.
    void adopt_local_particles();
    /// Every per-particle array this Simulation holds, for the decomposition.
    parallel::LocalParticles local_particles();
    /// Sets the periods (model.periodic_x: the track length L_x; model.periodic_y: the width) in
    /// the SPH and force models; checks each is long enough for a unique minimum image.
    void configure_periodic_box();
    /// drive.slider_start_height = "equilibrium": shifts the slider (the whole model, before the
    /// decomposition; its anchors stay) to forces::equilibrium_lift, balanced as it starts.
    void lift_slider_to_equilibrium(bool moving);
    /// The interface springs' range (12) at the initial smoothing lengths: the pair's h_ij, or
    /// its a_CG (interface.range).
    double interface_range() const;
    double max_signal_speed() const;
    double min_smoothing_length() const;
    double kappa_h_max() const;

    config::Config config_;
    model::CgModel cg_;
    sph::SphModel sph_;
    forces::ForceModel forces_;
    Integrator integrator_;
    bool implicit_damping_;  ///< run.damping = "implicit" (the staggered step's closing kick)
    /// half_: the half-step values of the kicked fields during a kdk step (empty otherwise).
    particles::ParticleState state_, half_, last_good_;
    /// The last step's du during a staggered step (its predictor of u for the second pass).
    std::vector<double> previous_du_;
    particles::ParticleTags tags_;
    particles::DerivedFields derived_;
    particles::Rates rates_;
    neighbors::VerletList list_;
    sph::RateWorkspace rate_workspace_;  ///< the pair passes' sums beyond rates_
    forces::InterfaceSprings interface_;
    parallel::Decomposition decomposition_;
    double dt_ = 0, auto_dt_ = 0, skin_ = 0;
    long steps_done_ = 0;
    std::size_t contacts_ = 0;
    /// rates_.du_start holds the next staggered step's start bracket (formed in the step
    /// before); false before a run's first step and after a rewind: the state pass forms it
    bool start_bracket_known_ = false;
    /// Positions (per particle) and κ h_max at the last Verlet-list build: the list (its pairs
    /// and their order), the decomposition and the rebuild criterion depend on these alone, so
    /// a checkpoint stores them.
    struct ListOrigin {
        std::vector<double> x, y, z;
        double kappa_h_max = 0;
    } list_origin_;
    std::size_t builds_restored_ = 0, builds_at_restore_ = 0;  ///< see neighbour_rebuilds()
};

}  // namespace tribosph::integrate
