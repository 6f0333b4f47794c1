#include "integrate/time_step.hpp"

#include <algorithm>
#include <cmath>

#include "forces/force_model.hpp"
#include "sph/equation_of_state.hpp"

namespace tribosph::integrate {

TimeStep choose_time_step(const config::Config& config, const model::CgModel& cg) {
    const auto sph = sph::SphModel::from(config, cg);
    const auto forces =
        forces::ForceModel::from(config.drive, config.interface, config.load, cg.a_cg_m,
                                 0.5 * (cg.substrate.a_cg_m + cg.slider.a_cg_m));
    const double k_max =
        std::max({forces.k_interface[0], forces.k_interface[1], forces.k_interface[2]});
    TimeStep ts{};
    double rate = 0.0, wave_rate = 0.0;  // the fastest body's: what sets dt
    for (const particles::Body b : {particles::Body::substrate, particles::Body::slider}) {
        const model::BodyModel& body = cg.body(b);
        const auto k = static_cast<std::size_t>(b);
        const double mu = sph.of(b).shear_modulus;
        const double c_eos = sph::equation_of_state(sph, b, body.rho0, config.sph.u0_J_kg).c;
        ts.c_longitudinal[k] = std::sqrt(c_eos * c_eos + 4.0 / 3.0 * mu / body.rho0);
        ts.c_shear[k] = std::sqrt(mu / body.rho0);
        const double drive = b == particles::Body::slider ? forces.K : 0.0;
        const double omega = std::sqrt((drive + k_max) / body.m_cg_kg);
        const double waves = ts.c_longitudinal[k] / body.h0_m;  // 1 / the crossing time of h0
        ts.dt_limit[k] = config.run.courant / std::max(waves, omega);
        ts.omega_spring = std::max(ts.omega_spring, omega);
        if (waves > wave_rate) wave_rate = waves, ts.c_max = ts.c_longitudinal[k];
        rate = std::max({rate, waves, omega});
    }
    ts.limited_by = ts.omega_spring > wave_rate ? "springs" : "longitudinal wave";
    ts.auto_dt = config.run.courant / rate;
    ts.dt = config.run.dt_ps ? *config.run.dt_ps * 1e-12 : ts.auto_dt;
    ts.courant = rate * ts.dt;
    ts.warn = config.run.dt_ps.has_value() && ts.courant > config.run.courant_warn;
    return ts;
}

long total_steps(const config::Config& config, double dt) {
    if (config.run.steps > 0) return config.run.steps;
    const double travel = config.run.sliding_um * 1e-6;
    const double v = std::abs(config.drive.velocity_m_s);
    if (v == 0.0) return 0;
    const double start =
        forces::ForceModel::from(config.drive, config.interface, config.load, 0.0, 0.0)
            .start_duration();
    return static_cast<long>(std::ceil(start / dt + travel / (v * dt) - 1e-9));
}

RunLength run_length(const config::Config& config) {
    const auto cg = model::build_cg_model(config);
    const TimeStep ts = choose_time_step(config, cg);
    return {ts, total_steps(config, ts.dt)};
}

}  // namespace tribosph::integrate
