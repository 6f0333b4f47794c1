// The time step of integrate::Simulation, one function per Integrator (SPEC §5).
#include "integrate/leapfrog.hpp"
#include "integrate/simulation.hpp"
#include "sph/sph_rates.hpp"

namespace tribosph::integrate {

void Simulation::step() {
    copy_state(state_, last_good_);
    if (integrator_ == Integrator::kdk)
        step_kdk();
    else
        step_staggered();
    ++steps_done_;
}

void Simulation::step_kdk() {
    const bool evolve_fixed = config_.model.fixed_layers_evolve_state;
    const double half = 0.5 * dt_;
    kick(state_, rates_, tags_, half, evolve_fixed);
    drift(state_, tags_, dt_);
    // the predicted full-step v, ρ, u, S go to half_ and are swapped in: the rates are evaluated
    // at the prediction while half_ keeps the half-step values, which the second kick starts from
    kick_into(state_, rates_, tags_, half, evolve_fixed, half_);
    swap_kicked_fields(state_, half_);
    state_.time = last_good_.time + dt_;
    evaluate_rates();
    swap_kicked_fields(state_, half_);
    kick(state_, rates_, tags_, half, evolve_fixed);
    project_traceless(state_);
}

void Simulation::step_staggered() {
    const bool evolve_fixed = config_.model.fixed_layers_evolve_state;
    const double half = 0.5 * dt_;
    // v^{n+1/2} = v^n + dt/2 a^n, x^{n+1} = x^n + dt v^{n+1/2}
    kick_velocity_and_drift(state_, rates_, tags_, half, dt_);
    state_.time = last_good_.time + dt_;
    // first pass at (x^{n+1}, v^{n+1/2}, h^n): dρ (1), dS (7)–(9); ρ^{n+1}, S^{n+1}; and, where
    // no step went before to form it (the run's first), the bracket of (3) of the first
    // half-kick, σ/ρ²|ⁿ with the kernel gradient at x^n, h^n
    // (The state pass reads h and V, which depend on ρ alone: those of the last step's second
    // pass are current; σ/ρ², p and c it reads only where it forms the start bracket.)
    prepare_pair_pass(false, start_bracket_known_);
    sph::compute_sph_rates(
        sph_, state_, tags_, derived_, list_, rates_,
        start_bracket_known_ ? sph::RatePass::state : sph::RatePass::state_and_start_bracket,
        rate_workspace_, dt_);
    hold_fixed_layers_state(sph::RatePass::state);
    // second pass at (x^{n+1}, v^{n+1/2}, ρ^{n+1}, S^{n+1}, u*): a^{n+1} (2); du (3) with the
    // brackets of both half-kicks, the first pass's and σ/ρ² now with the kernel gradient at
    // x^{n+1}, h^{n+1}, so that the energy gained matches the work of the half-kicks with a^n
    // and a^{n+1} (eqs. 2–3 share their bracket); and the next step's start bracket. u* = u^n + dt
    // du^{n−1} (the last step's rate) is u^{n+1} to O(dt²): with u^n instead, the pressure of
    // a^{n+1} would lag by dt du and the budget drift at first order.
    kick_state_fields(state_, rates_, tags_, dt_, evolve_fixed, previous_du_);  // ρ, S; u*
    {
        parallel::FieldSet updated;
        updated.add(state_.rho), updated.add(state_.u);
        updated.add(state_.sxx), updated.add(state_.syy), updated.add(state_.szz);
        updated.add(state_.sxy), updated.add(state_.sxz), updated.add(state_.syz);
        updated.add(rates_.ax), updated.add(rates_.ay), updated.add(rates_.az);  // a^n
        decomposition_.update_ghosts(updated);
    }
    sph::update_derived_fields(sph_, state_, tags_, derived_);
    sph::compute_sph_rates(sph_, state_, tags_, derived_, list_, rates_,
                           sph::RatePass::accelerations, rate_workspace_, dt_);
    hold_fixed_layers_state(sph::RatePass::accelerations);
    add_forces();
    // the artificial viscosity's heat completed to that with v^{n+1}; u^{n+1} = u^n + dt du^n =
    // u* + dt (du^n − du^{n−1}); v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}
    const DampingClose damping{implicit_damping_, forces_.gamma_dis,
                               forces_.drive_velocity(state_.time)};
    close_staggered_step(state_, rates_, tags_, derived_, dt_, evolve_fixed, previous_du_, damping);
    start_bracket_known_ = true;
}

}  // namespace tribosph::integrate
