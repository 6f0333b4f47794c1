#include "integrate/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "config/config_error.hpp"
#include "forces/external_forces.hpp"
#include "integrate/leapfrog.hpp"
#include "integrate/time_step.hpp"
#include "model/lattice_builder.hpp"
#include "sph/sph_rates.hpp"

namespace tribosph::integrate {

Simulation::Simulation(const config::Config& config)
    : config_(config),
      cg_(model::build_cg_model(config.material, config.model, config.sph)),
      sph_(sph::SphModel::from(config.sph, config.material.shear_modulus_GPa,
                               config.material.density_g_cm3)),
      forces_(forces::ForceModel::from(config.drive, config.interface, config.load, cg_.a_cg_m)) {
    model::build_lattice(cg_, config.model, state_, tags_);
    const std::size_t n = state_.size();
    derived_.resize(n);
    rates_.resize(n);
    const bool moving = config.drive.slider_initial_velocity == "drive";
    for (std::size_t i = 0; i < n; ++i) {
        state_.rho[i] = cg_.rho0;
        state_.u[i] = config.sph.u0_J_kg;
        if (tags_.is_slider(i) && moving) state_.vx[i] = forces_.velocity;
    }
    skin_ = config.neighbors.skin_h * cg_.h0_m;
    if (config.model.periodic_y) configure_periodic_y();
    evaluate_rates();
    const TimeStep ts = choose_time_step(config, cg_);
    auto_dt_ = ts.auto_dt;
    dt_ = ts.dt;
    last_good_ = state_;
}

void Simulation::configure_periodic_y() {
    const double width = static_cast<double>(cg_.substrate.cells[1]) * cg_.a_cg_m;
    // The minimum image is unique only while the list radius stays below half the period.
    const double list_radius = sph_.kappa * cg_.h0_m + skin_;
    if (width < 2.0 * list_radius * 1.05)
        throw config::ConfigError(fmt::format(
            "model.periodic_y = true: the width {:.6g} um is less than twice the neighbour radius "
            "{:.6g} um (+5% margin); widen the bodies or leave periodic_y false",
            width * 1e6, list_radius * 1e6));
    sph_.periodic.length = width;
    forces_.periodic.length = width;
}

double Simulation::max_signal_speed() const {
    double c = std::sqrt(sph_.shear_modulus / cg_.rho0);
    for (const double ci : derived_.c) c = std::max(c, ci);
    return c;
}

double Simulation::min_smoothing_length() const {
    return *std::min_element(derived_.h.begin(), derived_.h.end());
}

double Simulation::courant() const {
    return max_signal_speed() * dt_ / min_smoothing_length();
}

void Simulation::evaluate_rates() {
    sph::update_derived_fields(sph_, state_, tags_, derived_);
    const double kappa_h_max = sph_.kappa * *std::max_element(derived_.h.begin(), derived_.h.end());
    if (list_.needs_rebuild(state_, tags_, kappa_h_max)) {
        list_.build(state_, tags_, kappa_h_max, skin_, sph_.cross_body, sph_.periodic);
        list_origin_.x = state_.x;
        list_origin_.y = state_.y;
        list_origin_.z = state_.z;
        list_origin_.kappa_h_max = kappa_h_max;
    }
    sph::compute_sph_rates(sph_, state_, tags_, derived_, list_, rates_);
    if (!config_.model.fixed_layers_evolve_state) {
        for (std::size_t i = 0; i < state_.size(); ++i) {
            if (!tags_.fixed[i]) continue;
            rates_.drho[i] = rates_.du[i] = rates_.du_visc[i] = 0.0;
            rates_.dsxx[i] = rates_.dsyy[i] = rates_.dszz[i] = 0.0;
            rates_.dsxy[i] = rates_.dsxz[i] = rates_.dsyz[i] = 0.0;
        }
    }
    contacts_ = interface_.apply(forces_, state_, tags_, derived_, rates_);
    forces::add_external_accelerations(forces_, state_, tags_, rates_);
}

void Simulation::step() {
    last_good_ = state_;
    const bool evolve_fixed = config_.model.fixed_layers_evolve_state;
    const double half = 0.5 * dt_;
    kick(state_, rates_, tags_, half, evolve_fixed);
    copy_kicked_fields(state_, half_);
    drift(state_, tags_, dt_);
    kick(state_, rates_, tags_, half, evolve_fixed);  // predicted full-step v, ρ, u, S
    state_.time = last_good_.time + dt_;
    evaluate_rates();
    copy_kicked_fields(half_, state_);
    kick(state_, rates_, tags_, half, evolve_fixed);
    project_traceless(state_);
    ++steps_done_;
}

void Simulation::restore(const particles::ParticleState& state, long steps_done) {
    if (state.size() != state_.size())
        throw std::invalid_argument(fmt::format("restore: {} particles given, the model has {}",
                                                state.size(), state_.size()));
    state_ = state;
    last_good_ = state;
    steps_done_ = steps_done;
    evaluate_rates();
}

analysis::Observables Simulation::observe() const {
    return analysis::observe(forces_, state_, tags_, rates_);
}

std::optional<std::string> Simulation::check_stability() const {
    const auto& s = state_;
    const auto& run = config_.run;
    const double max_disp = run.max_displacement_a_cg * cg_.a_cg_m;
    // Mean displacement of each body since t = 0: the bound is on deformation, not on the
    // body's rigid motion (a slider started at rest lags its anchors by V t).
    double mean_disp[2][3] = {{0, 0, 0}, {0, 0, 0}};
    std::size_t count[2] = {0, 0};
    for (std::size_t i = 0; i < s.size(); ++i) {
        const int b = static_cast<int>(tags_.body[i]);
        mean_disp[b][0] += s.x[i] - tags_.x0[i];
        mean_disp[b][1] += s.y[i] - tags_.y0[i];
        mean_disp[b][2] += s.z[i] - tags_.z0[i];
        ++count[b];
    }
    for (int b = 0; b < 2; ++b)
        for (double& d : mean_disp[b]) d /= static_cast<double>(std::max<std::size_t>(count[b], 1));
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double fields[] = {s.x[i],   s.y[i],   s.z[i],   s.vx[i],  s.vy[i],
                                 s.vz[i],  s.rho[i], s.u[i],   s.sxx[i], s.syy[i],
                                 s.szz[i], s.sxy[i], s.sxz[i], s.syz[i]};
        if (!std::all_of(std::begin(fields), std::end(fields),
                         [](double f) { return std::isfinite(f); }))
            return fmt::format("particle {} has a non-finite field (NaN or Inf)", i);
        const bool slider = tags_.is_slider(i);
        const double v_drive = slider ? forces_.velocity : 0.0;
        const double dvx = s.vx[i] - v_drive;
        const double speed = std::sqrt(dvx * dvx + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
        if (speed > run.max_speed_m_s)
            return fmt::format(
                "particle {} moves at {:.4g} m/s relative to its drive velocity "
                "(bound run.max_speed_m_s = {:.4g})",
                i, speed, run.max_speed_m_s);
        const double* d = mean_disp[static_cast<int>(tags_.body[i])];
        const double dx = s.x[i] - tags_.x0[i] - d[0], dy = s.y[i] - tags_.y0[i] - d[1],
                     dz = s.z[i] - tags_.z0[i] - d[2];
        const double disp = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (disp > max_disp)
            return fmt::format(
                "particle {} has moved {:.4g} a_CG relative to its body (bound "
                "run.max_displacement_a_cg = {:.4g})",
                i, disp / cg_.a_cg_m, run.max_displacement_a_cg);
        const double ratio = s.rho[i] / cg_.rho0;
        if (ratio > run.max_density_ratio || ratio < 1.0 / run.max_density_ratio)
            return fmt::format(
                "particle {} has density {:.4g} rho0 (bound run.max_density_ratio = "
                "{:.4g})",
                i, ratio, run.max_density_ratio);
    }
    return std::nullopt;
}

}  // namespace tribosph::integrate
