#include "integrate/time_step.hpp"

#include <algorithm>
#include <cmath>

#include "forces/force_model.hpp"
#include "sph/equation_of_state.hpp"

namespace tribosph::integrate {

TimeStep choose_time_step(const config::Config& config, const model::CgModel& cg) {
    const auto sph = sph::SphModel::from(config.sph, config.material.shear_modulus_GPa,
                                         config.material.density_g_cm3);
    const auto forces =
        forces::ForceModel::from(config.drive, config.interface, config.load, cg.a_cg_m);
    const double c_eos = sph::equation_of_state(sph, cg.rho0, config.sph.u0_J_kg).c;
    const double k_max =
        std::max({forces.k_interface[0], forces.k_interface[1], forces.k_interface[2]});
    TimeStep ts{};
    ts.c_max = std::sqrt(c_eos * c_eos + 4.0 / 3.0 * sph.shear_modulus / cg.rho0);
    ts.omega_spring = std::sqrt((forces.K + k_max) / cg.m_cg_kg);
    const double wave_rate = ts.c_max / cg.h0_m;  // 1 / (the wave's crossing time of h0)
    const bool springs = ts.omega_spring > wave_rate;
    ts.limited_by = springs ? "springs" : "longitudinal wave";
    const double rate = springs ? ts.omega_spring : wave_rate;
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
        forces::ForceModel::from(config.drive, config.interface, config.load, 0.0).start_duration();
    return static_cast<long>(std::ceil(start / dt + travel / (v * dt) - 1e-9));
}

RunLength run_length(const config::Config& config) {
    const auto cg = model::build_cg_model(config.material, config.model, config.sph);
    const TimeStep ts = choose_time_step(config, cg);
    return {ts, total_steps(config, ts.dt)};
}

}  // namespace tribosph::integrate
