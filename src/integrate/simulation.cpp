#include "integrate/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "config/config_error.hpp"
#include "forces/equilibrium_height.hpp"
#include "forces/external_forces.hpp"
#include "integrate/leapfrog.hpp"
#include "integrate/time_step.hpp"
#include "model/lattice_builder.hpp"
#include "parallel/grid_choice.hpp"
#include "particles/parallel_threshold.hpp"
#include "particles/particle_fields.hpp"
#include "sph/sph_rates.hpp"

namespace tribosph::integrate {

Simulation::Simulation(const config::Config& config, parallel::Communicator comm)
    : config_(config),
      cg_(model::build_cg_model(config)),
      sph_(sph::SphModel::from(config, cg_)),
      forces_(forces::ForceModel::from(config.drive, config.interface, config.load, cg_.a_cg_m,
                                       0.5 * (cg_.substrate.a_cg_m + cg_.slider.a_cg_m))),
      integrator_(config.run.integrator == "kdk" ? Integrator::kdk : Integrator::staggered),
      implicit_damping_(config.run.damping == "implicit") {
    skin_ = config.neighbors.skin_h * cg_.h0_max_m;
    configure_periodic_box();
    decomposition_ = parallel::Decomposition(
        comm,
        parallel::GridCuts(
            cg_, parallel::choose_grid(cg_, comm.size(), sph_.kappa * cg_.h0_max_m + skin_,
                                       config.parallel.decomposition,
                                       {config.model.periodic_x, config.model.periodic_y})),
        sph_.cross_body, sph_.periodic);
    // Each rank builds only the particles it owns (their ghosts come from their owners).
    model::build_lattice(cg_, config.model, decomposition_.cuts().home(comm.rank()), state_, tags_);
    const bool moving = config.drive.slider_initial_velocity == "drive";
    for (std::size_t i = 0; i < state_.size(); ++i) {
        state_.rho[i] = cg_.body(tags_.body[i]).rho0;
        state_.u[i] = config.sph.u0_J_kg;
        if (tags_.is_slider(i) && moving) state_.vx[i] = forces_.velocity;
    }
    forces::distribute_load(forces_, tags_, comm);
    if (config.drive.slider_start_height == "equilibrium") lift_slider_to_equilibrium(moving);
    const std::size_t local = state_.size();
    last_good_ = state_;
    if (integrator_ == Integrator::kdk)
        particles::for_each_kicked_field(half_, [local](auto& v) { v.assign(local, 0.0); });
    list_origin_ = {{state_.x.begin(), state_.x.end()},
                    {state_.y.begin(), state_.y.end()},
                    {state_.z.begin(), state_.z.end()},
                    0.0};
    rates_.resize(local);
    adopt_local_particles();
    evaluate_rates();
    const TimeStep ts = choose_time_step(config, cg_);
    auto_dt_ = ts.auto_dt;
    dt_ = ts.dt;
    last_good_ = state_;
}

double Simulation::interface_range() const {
    return forces_.range == forces::InterfaceRange::pair_h
               ? 0.5 * (cg_.substrate.h0_m + cg_.slider.h0_m)
               : forces_.pair_a_cg;
}

void Simulation::lift_slider_to_equilibrium(bool moving) {
    const double range = interface_range();
    // The substrate's highest-layer particles that this rank's lowest slider particles can meet
    // (within the range, for any x-shift up to one a_CG), built from the lattice for the purpose:
    // the substrate's columns around where this rank's slider particles lie.
    double lo[2] = {std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[2] = {-lo[0], -lo[1]};
    for (std::size_t i = 0; i < state_.size(); ++i)
        if (tags_.is_slider(i)) {
            lo[0] = std::min(lo[0], state_.x[i]), hi[0] = std::max(hi[0], state_.x[i]);
            lo[1] = std::min(lo[1], state_.y[i]), hi[1] = std::max(hi[1], state_.y[i]);
        }
    model::LatticePart around;  // its slider block stays empty
    if (lo[0] <= hi[0]) {
        const double a = cg_.substrate.a_cg_m;
        const long reach = static_cast<long>(std::ceil((range + forces_.a_cg) / a)) + 2;
        const auto column = [&](double v) { return static_cast<long>(std::floor(v / a)); };
        const auto& n = cg_.substrate.cells;
        auto& b = around.block[0];
        // On a periodic track the slider's cells may lie past the track's end: take all of x.
        b.i_lo = config_.model.periodic_x ? 0 : std::max(0L, column(lo[0]) - reach);
        b.i_hi = config_.model.periodic_x ? n[0] : std::min(n[0], column(hi[0]) + reach + 1);
        b.j_lo = config_.model.periodic_y ? 0 : std::max(0L, column(lo[1]) - reach);
        b.j_hi = config_.model.periodic_y ? n[1] : std::min(n[1], column(hi[1]) + reach + 1);
    }
    particles::ParticleState substrate;
    particles::ParticleTags substrate_tags;
    model::build_lattice(cg_, config_.model, around, substrate, substrate_tags);
    model::list_layers(cg_, substrate_tags);
    model::list_layers(cg_, tags_);
    // Without springs in z (drive.spring_axes) nothing holds the slider but the interface: it
    // starts balanced where it stands, not on the average of one passage (over the hollows that
    // average could leave it out of range).
    const bool held_in_z = forces_.spring_axes[2] != 0.0;
    const double lift = forces::equilibrium_lift(
        forces_, state_, tags_, substrate, substrate_tags, range,
        moving && held_in_z ? forces::Balance::sliding : forces::Balance::at_rest, comm());
    for (std::size_t i = 0; i < state_.size(); ++i)
        if (tags_.is_slider(i)) state_.z[i] += lift;
}

parallel::LocalParticles Simulation::local_particles() {
    parallel::LocalParticles p;
    auto add = [&](auto& v) { p.fields.add(v); };
    // A ghost needs its state, its tags and its list-build position; the rest (half-step and
    // last good state, rates) is only ever used for owned particles.
    auto add_to_both = [&](auto& v) { p.fields.add(v), p.halo.add(v); };
    particles::for_each_field(state_, add_to_both);
    if (integrator_ == Integrator::kdk) particles::for_each_kicked_field(half_, add);
    particles::for_each_field(last_good_, add);
    particles::for_each_field(tags_, add_to_both);
    particles::for_each_field(rates_, add);
    add_to_both(list_origin_.x), add_to_both(list_origin_.y), add_to_both(list_origin_.z);
    p.gid = &tags_.gid;
    p.owned = &tags_.owned;
    p.body = &tags_.body;
    p.x = &list_origin_.x, p.y = &list_origin_.y, p.z = &list_origin_.z;
    return p;
}

void Simulation::adopt_local_particles() {
    model::list_layers(cg_, tags_);
    derived_.resize(state_.size());
}

void Simulation::configure_periodic_box() {
    // The minimum image is unique only while the list radius stays below half the period.
    const double list_radius = sph_.kappa * cg_.h0_max_m + skin_;
    const bool periodic[2] = {config_.model.periodic_x, config_.model.periodic_y};
    const char* key[2] = {"model.periodic_x", "model.periodic_y"};
    const char* what[2] = {"track length L_x", "width"};
    for (int axis = 0; axis < 2; ++axis) {
        if (!periodic[axis]) continue;
        const double length = static_cast<double>(cg_.substrate.cells[axis]) * cg_.a_cg_m;
        if (length < 2.0 * list_radius * 1.05)
            throw config::ConfigError(fmt::format(
                "{} = true: the {} {:.6g} um is less than twice the neighbour radius {:.6g} um "
                "(+5% margin); enlarge the substrate or set {} = false",
                key[axis], what[axis], length * 1e6, list_radius * 1e6, key[axis]));
        sph_.periodic.length[axis] = length;
        forces_.periodic.length[axis] = length;
    }
    // A finite slider on the track must not reach its own back edge across the wrap.
    const double gap = static_cast<double>(cg_.substrate.cells[0]) * cg_.substrate.a_cg_m -
                       static_cast<double>(cg_.slider.cells[0]) * cg_.slider.a_cg_m;
    if (cg_.layout == model::TrackLayout::finite_slider && gap < list_radius * 1.05)
        throw config::ConfigError(fmt::format(
            "model.slider_um: periodic_x = true with a slider {:.6g} um shorter than the track: "
            "its front edge would meet its own back edge across the wrap (the gap must be at "
            "least the neighbour radius {:.6g} um +5%); allowed: a slider as long as the "
            "substrate (periodic) or shorter by at least {} cells",
            gap * 1e6, list_radius * 1e6,
            static_cast<long>(std::ceil(list_radius * 1.05 / cg_.slider.a_cg_m))));
}

double Simulation::max_signal_speed() const {
    double c2 = 0.0;  // longitudinal: c_L² = c_i² + (4/3) μ/ρ_i
    for (std::size_t i = 0; i < derived_.c.size(); ++i)
        if (tags_.owned[i])
            c2 = std::max(c2, derived_.c[i] * derived_.c[i] +
                                  4.0 / 3.0 * sph_.of(tags_.body[i]).shear_modulus / state_.rho[i]);
    return comm().max(std::sqrt(c2));
}

double Simulation::min_smoothing_length() const {
    double h = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < derived_.h.size(); ++i)
        if (tags_.owned[i]) h = std::min(h, derived_.h[i]);
    return comm().min(h);
}

double Simulation::kappa_h_max() const {
    double h = 0;  // a maximum: the same for any number of threads
    const std::size_t n = derived_.h.size();
#pragma omp parallel for schedule(static) reduction(max : h) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i)
        if (tags_.owned[i]) h = std::max(h, derived_.h[i]);
    return sph_.kappa * comm().max(h);
}

double Simulation::courant() const {
    return max_signal_speed() * dt_ / min_smoothing_length();
}

void Simulation::evaluate_rates(bool force_rebuild) {
    prepare_pair_pass(force_rebuild);
    sph::compute_sph_rates(sph_, state_, tags_, derived_, list_, rates_, sph::RatePass::all,
                           rate_workspace_, dt_);
    hold_fixed_layers_state(sph::RatePass::all);
    add_forces();
}

void Simulation::prepare_pair_pass(bool force_rebuild, bool derived_current) {
    {
        parallel::FieldSet current;
        particles::for_each_field(state_, [&](auto& v) { current.add(v); });
        decomposition_.update_ghosts(current);
    }
    if (!derived_current) sph::update_derived_fields(sph_, state_, tags_, derived_);
    const double kappa_h = kappa_h_max();
    if (force_rebuild || list_.needs_rebuild(state_, tags_, kappa_h, comm()))
        rebuild_neighbourhood(kappa_h);
}

void Simulation::hold_fixed_layers_state(sph::RatePass pass) {
    if (config_.model.fixed_layers_evolve_state) return;
    for (std::size_t i = 0; i < state_.size(); ++i) {
        if (!tags_.fixed[i]) continue;
        rates_.du[i] = rates_.du_visc[i] = 0.0;
        if (pass == sph::RatePass::accelerations) continue;
        rates_.drho[i] = 0.0;
        rates_.dsxx[i] = rates_.dsyy[i] = rates_.dszz[i] = 0.0;
        rates_.dsxy[i] = rates_.dsxz[i] = rates_.dsyz[i] = 0.0;
    }
}

void Simulation::add_forces() {
    contacts_ = interface_.apply(forces_, state_, tags_, derived_, rates_, comm());
    forces::add_external_accelerations(forces_, state_, tags_, rates_);
}

void Simulation::rebuild_neighbourhood(double kappa_h) {
    list_origin_.x.assign(state_.x.begin(), state_.x.end());  // in place: no second copy
    list_origin_.y.assign(state_.y.begin(), state_.y.end());
    list_origin_.z.assign(state_.z.begin(), state_.z.end());
    list_origin_.kappa_h_max = kappa_h;
    auto local = local_particles();
    decomposition_.redistribute(local, kappa_h + skin_);
    adopt_local_particles();
    sph::update_derived_fields(sph_, state_, tags_, derived_);
    list_.build(state_, tags_, kappa_h, skin_, sph_.cross_body, sph_.periodic);
}

void Simulation::restore(const particles::ParticleState& whole, long steps_done) {
    if (whole.size() != static_cast<std::size_t>(cg_.n_cg))
        throw std::invalid_argument(
            fmt::format("restore: {} particles given, the model has {}", whole.size(), cg_.n_cg));
    std::vector<const particles::Field*> from;
    std::vector<particles::Field*> to;
    particles::for_each_field(whole, [&](const auto& v) { from.push_back(&v); });
    particles::for_each_field(state_, [&](auto& v) { to.push_back(&v); });
    for (std::size_t k = 0; k < to.size(); ++k)
        for (std::size_t i = 0; i < state_.size(); ++i) (*to[k])[i] = (*from[k])[tags_.gid[i]];
    state_.time = whole.time;
    last_good_ = state_;
    steps_done_ = steps_done;
    evaluate_rates();
}

analysis::Observables Simulation::observe() const {
    return analysis::observe(forces_, state_, tags_, rates_, comm());
}

std::optional<std::string> Simulation::check_stability() const {
    const auto& s = state_;
    const auto& run = config_.run;
    const double max_disp = run.max_displacement_a_cg * cg_.a_cg_m;
    // Mean displacement of each body since t = 0: the bound is on deformation, not on the
    // body's rigid motion (a slider started at rest lags its anchors by V t).
    // Σ dx, Σ dy, Σ dz, count per body: each thread over its share, added in the threads' order
    const std::size_t n = s.size();
    const auto shares = particles::parts_by_thread_share<std::array<double, 8>>(
        n, [&](std::size_t first, std::size_t last) {
            std::array<double, 8> sums{};
            for (std::size_t i = first; i < last; ++i) {
                if (!tags_.owned[i]) continue;
                double* d = sums.data() + 4 * static_cast<std::size_t>(tags_.body[i]);
                d[0] += s.x[i] - tags_.x0[i];
                d[1] += s.y[i] - tags_.y0[i];
                d[2] += s.z[i] - tags_.z0[i];
                d[3] += 1.0;
            }
            return sums;
        });
    std::vector<double> mean(8, 0.0);
    for (const auto& share : shares)
        for (std::size_t k = 0; k < 8; ++k) mean[k] += share[k];
    comm().sum(mean);
    for (std::size_t b = 0; b < 2; ++b)
        for (std::size_t k = 0; k < 3; ++k) mean[4 * b + k] /= std::max(mean[4 * b + 3], 1.0);

    struct Measures {
        bool finite;
        double speed, disp, ratio;
    };
    // Without branches, so that the loop below vectorises: a field is finite where f − f = 0,
    // and a sum of such differences is 0 where all are.
    const double v_slider = forces_.drive_velocity(s.time);
    const double rho0[2] = {cg_.substrate.rho0, cg_.slider.rho0};
    const double* mean_of = mean.data();
    auto measure = [&](std::size_t i) {
        const double finite = (s.x[i] - s.x[i]) + (s.y[i] - s.y[i]) + (s.z[i] - s.z[i]) +
                              (s.vx[i] - s.vx[i]) + (s.vy[i] - s.vy[i]) + (s.vz[i] - s.vz[i]) +
                              (s.rho[i] - s.rho[i]) + (s.u[i] - s.u[i]) + (s.sxx[i] - s.sxx[i]) +
                              (s.syy[i] - s.syy[i]) + (s.szz[i] - s.szz[i]) +
                              (s.sxy[i] - s.sxy[i]) + (s.sxz[i] - s.sxz[i]) + (s.syz[i] - s.syz[i]);
        const bool slider = tags_.body[i] == particles::Body::slider;
        const double dvx = s.vx[i] - (slider ? v_slider : 0.0);
        const double* d = mean_of + (slider ? 4 : 0);
        const double dx = s.x[i] - tags_.x0[i] - d[0], dy = s.y[i] - tags_.y0[i] - d[1],
                     dz = s.z[i] - tags_.z0[i] - d[2];
        return Measures{finite == 0.0, std::sqrt(dvx * dvx + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]),
                        std::sqrt(dx * dx + dy * dy + dz * dz), s.rho[i] / rho0[slider ? 1 : 0]};
    };
    const double ratio_max = run.max_density_ratio, ratio_min = 1.0 / run.max_density_ratio;
    auto at_fault_by = [&](const Measures& m) {
        return !m.finite | (m.speed > run.max_speed_m_s) | (m.disp > max_disp) |
               (m.ratio > ratio_max) | (m.ratio < ratio_min);
    };
    // The first owned particle at fault here (particles are in ascending global id).
    std::size_t first_here = n;
#pragma omp parallel for simd schedule(static) \
    reduction(min                              \
              : first_here) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i)
        if ((tags_.owned[i] != 0) & at_fault_by(measure(i))) first_here = std::min(first_here, i);
    std::string problem;
    std::uint64_t at_fault = std::numeric_limits<std::uint64_t>::max();
    if (first_here < n) {
        const std::uint32_t id = tags_.gid[first_here];
        const Measures m = measure(first_here);
        if (!m.finite)
            problem = fmt::format("particle {} has a non-finite field (NaN or Inf)", id);
        else if (m.speed > run.max_speed_m_s)
            problem = fmt::format(
                "particle {} moves at {:.4g} m/s relative to its drive velocity "
                "(bound run.max_speed_m_s = {:.4g})",
                id, m.speed, run.max_speed_m_s);
        else if (m.disp > max_disp)
            problem = fmt::format(
                "particle {} has moved {:.4g} a_CG relative to its body (bound "
                "run.max_displacement_a_cg = {:.4g})",
                id, m.disp / cg_.a_cg_m, run.max_displacement_a_cg);
        else
            problem = fmt::format(
                "particle {} has density {:.4g} rho0 (bound run.max_density_ratio = "
                "{:.4g})",
                id, m.ratio, run.max_density_ratio);
        at_fault = id;
    }
    const std::uint64_t first = comm().min(at_fault);
    if (first == std::numeric_limits<std::uint64_t>::max()) return contact_problem();
    return comm().broadcast_from(problem, at_fault == first);
}

std::optional<std::string> Simulation::contact_problem() const {
    if (forces_.spring_axes[2] != 0.0) return std::nullopt;  // the springs (11) hold it in z
    const std::string axes = config_.drive.spring_axes;
    if (contacts_ == 0) {
        // In flight: thrown off the substrate's corrugation (a slip), the load pulls it back; it
        // has left once its lowest surface particle is more than run.max_flight_a_cg beyond the
        // range above the substrate's highest.
        double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
        for (const std::uint32_t i : tags_.slider_bottom) lowest = std::min(lowest, state_.z[i]);
        for (const std::uint32_t i : tags_.substrate_top) highest = std::max(highest, state_.z[i]);
        const double flight = comm().min(lowest) - comm().max(highest) - interface_range();
        if (flight <= config_.run.max_flight_a_cg * cg_.a_cg_m) return std::nullopt;
        return fmt::format(
            "the slider lost all contact with the substrate: with drive.spring_axes = \"{}\" only "
            "the interface springs (12) hold it in z, and none is in range: its face is {:.4g} "
            "a_CG beyond their range (bound run.max_flight_a_cg = {:.4g}; the load {:.6g} uN did "
            "not keep it down)",
            axes, flight / cg_.a_cg_m, config_.run.max_flight_a_cg, forces_.load * 1e6);
    }
    // The mean height of each body's surface particles: the slider's below the substrate's is
    // a slider that has sunk through the interface.
    std::vector<double> sums(4, 0.0);
    for (const std::uint32_t i : tags_.slider_bottom) sums[0] += state_.z[i], sums[1] += 1.0;
    for (const std::uint32_t i : tags_.substrate_top) sums[2] += state_.z[i], sums[3] += 1.0;
    comm().sum(sums);
    const double slider = sums[0] / std::max(sums[1], 1.0),
                 substrate = sums[2] / std::max(sums[3], 1.0);
    if (slider < substrate)
        return fmt::format(
            "the slider sank through the interface: its surface particles lie {:.4g} a_CG below "
            "the substrate's on average (drive.spring_axes = \"{}\": the load {:.6g} uN against "
            "the interface springs (12) alone)",
            (substrate - slider) / cg_.a_cg_m, axes, forces_.load * 1e6);
    return std::nullopt;
}

}  // namespace tribosph::integrate
