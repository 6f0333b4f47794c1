#pragma once

#include "config/config.hpp"
#include "model/cg_model.hpp"

namespace tribosph::integrate {

/// The time step of a run (SPEC §5), fixed for the whole run and set from the initial state
/// (uniform h0 and the EOS sound speed at ρ0, u0):
///   auto_dt = run.courant · h0 / c_max,  c_max = max(c_shear, c(ρ0, u0)),  c_shear = sqrt(μ/ρ0),
/// dt = run.dt_ps if numeric, else auto_dt; courant = c_max dt / h0.
struct TimeStep {
    double auto_dt;
    double dt;
    double courant;
    double c_max;
    bool warn;  ///< a numeric dt whose Courant number exceeds run.courant_warn
};

TimeStep choose_time_step(const config::Config& config, const model::CgModel& cg);

/// Steps needed for the run: run.steps if > 0, else ceil((t_ramp + sliding / V) / dt), t_ramp
/// the drive's ramp (drive.ramp_ns, for a slider started at rest): sliding is the travel after it.
long total_steps(const config::Config& config, double dt);

/// The time step and the step count of the run that `config` describes (its CG model built
/// for it).
struct RunLength {
    TimeStep time_step;
    long steps;
};
RunLength run_length(const config::Config& config);

}  // namespace tribosph::integrate
