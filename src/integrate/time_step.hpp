#pragma once

#include <array>
#include <string>

#include "config/config.hpp"
#include "model/cg_model.hpp"

namespace tribosph::integrate {

/// The time step of a run (SPEC §5), fixed for the whole run and set from the initial state
/// (each body's h0, ρ0 and u0). The Courant number is measured against the fastest elastic wave,
/// the longitudinal one, of the stiffer body (the one with the largest c_L / h0),
///   c_L = sqrt((K + 4μ/3)/ρ0),  K = ρ0 c_eos² (ideal gas: K = h_cr p; linear EOS: K_bulk),
/// and the springs' oscillation is bounded by the same number: with the stiffest spring a
/// particle can feel, ω_spring = sqrt((K_PT + max k_α)/M_CG) on the slider (its particles hang on
/// the drive springs and the interface) and sqrt(max k_α / M_CG) on the substrate,
///   auto_dt = run.courant · min over the bodies of (h0 / c_L, 1 / ω_spring),
/// dt = run.dt_ps if numeric, else auto_dt; courant = dt · max(c_L / h0, ω_spring).
struct TimeStep {
    double auto_dt;
    double dt;
    double courant;
    double c_max;         ///< c_L [m/s] of the body that sets the wave limit
    double omega_spring;  ///< [rad/s], the larger of the bodies'
    /// Per body (particles::Body order): c_L, the shear wave's sqrt(μ/ρ0), and the largest dt
    /// each allows, run.courant / max(c_L / h0, ω_spring).
    std::array<double, 2> c_longitudinal, c_shear, dt_limit;
    std::string limited_by;  ///< "longitudinal wave" or "springs": what sets the Courant number
    bool warn;               ///< a numeric dt whose Courant number exceeds run.courant_warn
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
