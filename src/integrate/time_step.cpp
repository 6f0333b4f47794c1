#include "integrate/time_step.hpp"

#include <algorithm>
#include <cmath>

#include "forces/force_model.hpp"
#include "sph/equation_of_state.hpp"

namespace tribosph::integrate {

TimeStep choose_time_step(const config::Config& config, const model::CgModel& cg) {
    const auto sph = sph::SphModel::from(config.sph, config.material.shear_modulus_GPa,
                                         config.material.density_g_cm3);
    const double c_shear = std::sqrt(sph.shear_modulus / cg.rho0);
    const double c_eos = sph::equation_of_state(sph, cg.rho0, config.sph.u0_J_kg).c;
    TimeStep ts{};
    ts.c_max = std::max(c_shear, c_eos);
    ts.auto_dt = config.run.courant * cg.h0_m / ts.c_max;
    ts.dt = config.run.dt_ps ? *config.run.dt_ps * 1e-12 : ts.auto_dt;
    ts.courant = ts.c_max * ts.dt / cg.h0_m;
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
