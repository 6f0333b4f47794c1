// The time step of integrate::Simulation, one function per Integrator (SPEC §5).
#include "integrate/leapfrog.hpp"
#include "integrate/simulation.hpp"
#include "particles/parallel_threshold.hpp"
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
    kick_velocity(state_, rates_, tags_, half);
    drift(state_, tags_, dt_);
    state_.time = last_good_.time + dt_;
    // first pass at (x^{n+1}, v^{n+1/2}, ρ^n, u^n, S^n): dρ (1), du (3), dS (7)–(9)
    prepare_pair_pass(false);
    sph::compute_sph_rates(sph_, state_, tags_, derived_, list_, rates_, sph::RatePass::state);
    hold_fixed_layers_state(sph::RatePass::state);
    kick_state(state_, rates_, tags_, dt_, evolve_fixed);  // ρ^{n+1}, S^{n+1}, u* = u^n + dt du
    project_traceless(state_);
    first_du_.assign(rates_.du.begin(), rates_.du.end());
    first_du_visc_.assign(rates_.du_visc.begin(), rates_.du_visc.end());
    // second pass at (x^{n+1}, v^{n+1/2}, ρ^{n+1}, u*, S^{n+1}): a^{n+1} (2), du (3)
    {
        parallel::FieldSet updated;
        updated.add(state_.rho), updated.add(state_.u);
        updated.add(state_.sxx), updated.add(state_.syy), updated.add(state_.szz);
        updated.add(state_.sxy), updated.add(state_.sxz), updated.add(state_.syz);
        decomposition_.update_ghosts(updated);
    }
    sph::update_derived_fields(sph_, state_, tags_, derived_);
    sph::compute_sph_rates(sph_, state_, tags_, derived_, list_, rates_,
                           sph::RatePass::accelerations);
    hold_fixed_layers_state(sph::RatePass::accelerations);
    add_forces();
    // u^{n+1} = u^n + dt/2 (du_first + du_second): the energy rate of the step matches the mean
    // of the accelerations a^n and a^{n+1} that the two half-kicks of v apply (eqs. 2–3 share
    // their bracket), which keeps the total energy of the SPH part to O(dt²)
    const std::size_t n = state_.size();
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        const double second = rates_.du[i];
        rates_.du[i] = 0.5 * (first_du_[i] + second);
        rates_.du_visc[i] = 0.5 * (first_du_visc_[i] + rates_.du_visc[i]);
        state_.u[i] += half * (second - first_du_[i]);  // 0 for held fixed particles
    }
    kick_velocity(state_, rates_, tags_, half);  // v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}
}

}  // namespace tribosph::integrate
