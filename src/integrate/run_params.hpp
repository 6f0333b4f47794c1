#pragma once

#include <string>

#include "config/auto_or_number.hpp"
#include "config/key_constraint.hpp"

namespace tribosph::integrate {

/// [run]: time stepping, run length, output cadence and instability bounds (SPEC §5).
struct RunParams {
    std::string integrator = "staggered";  ///< integrate::Simulation::step
    std::string damping = "lagged";        ///< the dissipation (10) in the staggered step
    std::string precision = "double";      ///< of the SPH pair passes (sph::SphModel)
    config::AutoOrNumber dt_ps;            ///< empty = "auto" (Courant-limited)
    double courant = 0.7;
    double courant_warn = 1.0;
    double sliding_um = 8.55;
    long steps = 0;
    long output_every = 1;
    long checkpoint_every = 0;  ///< 0: only at the end, on interruption and on instability
    long snapshot_every = 0;    ///< 0: no snapshots
    long threads = 0;
    double max_speed_m_s = 1.0e4;
    double max_displacement_a_cg = 5.0;
    double max_density_ratio = 2.0;
    double max_flight_a_cg = 1.0;
    double max_energy_error = 1e-3;
    bool skip_memory_check = false;

    template <class Visitor>
    void visit(Visitor& v) {
        using config::Range;
        v.choice("integrator", integrator, {"staggered", "kdk"},
                 "time integrator [choice]: \"staggered\" (v kicked by the accelerations of S^n, "
                 "then rho, u, S advanced from the half-step velocity, then the accelerations of "
                 "S^n+1; two pair passes per step) or \"kdk\" (kick-drift-kick leapfrog with a "
                 "predicted full step, SPEC section 5; one pass)");
        v.choice("damping", damping, {"lagged", "implicit"},
                 "the dissipation (10) in the staggered step: \"lagged\" (a^{n+1}'s damping "
                 "from the half-step velocity v^{n+1/2}: first order in dt for its work, which "
                 "shows where a slider rings on its interface springs with z free) or "
                 "\"implicit\" (taken at v^{n+1} in the closing half-kick: second order; "
                 "docs/geometry.md); kdk takes it at its predicted velocity either way");
        v.choice("precision", precision, {"double", "mixed"},
                 "arithmetic of the SPH pair passes (1)-(9): \"double\" or \"mixed\" (single "
                 "precision, two listed clusters to a vector of 16 floats, positions, "
                 "velocities and accelerations as offsets from their cluster's origin, the sums "
                 "taken to double; the integrator, springs, interface, damping, observables, "
                 "energy ledger and checkpoints stay double either way; h >= 1e-7 m; "
                 "docs/method.md)");
        v.auto_or_number(
            "dt_ps", dt_ps, "ps",
            "time step: \"auto\" (courant * min h / c_max) or a fixed value, e.g. 285.0");
        v.number(
            "courant", courant, Range::positive, "1",
            "Courant number c_L dt / h0 used by dt_ps = \"auto\", on the longitudinal wave "
            "[choice]; 0.7 is 1.7x below the staggered scheme's measured limit (1.2) and keeps "
            "the reference case's CoF within 0.3 % of C = 0.025; kdk needs <= 0.115 (its "
            "former default, 0.1 on the shear wave)");
        v.number("courant_warn", courant_warn, Range::positive, "1",
                 "warn at start when a numeric dt exceeds this Courant number");
        v.number("sliding_um", sliding_um, Range::positive, "um",
                 "drive travel after the start (the ramp drive.ramp_ns): the run length");
        v.integer("steps", steps, 0, "1", "if > 0, the number of steps (overrides sliding_um)");
        v.integer("output_every", output_every, 1, "steps",
                  "time-series row every this many steps");
        v.integer("checkpoint_every", checkpoint_every, 0, "steps",
                  "DIR/checkpoint.h5 every this many steps; 0 = only at the end, on interruption "
                  "and on instability");
        v.integer(
            "snapshot_every", snapshot_every, 0, "steps",
            "ParaView snapshot (DIR/snapshots/) every this many steps, from step 0; 0 = none");
        v.integer("threads", threads, 0, "1", "OpenMP threads; 0 = OMP_NUM_THREADS or all cores");
        v.number("max_speed_m_s", max_speed_m_s, Range::positive, "m/s",
                 "instability bound: particle speed relative to its drive velocity");
        v.number("max_displacement_a_cg", max_displacement_a_cg, Range::positive, "a_CG",
                 "instability bound: displacement of a particle relative to its body's mean "
                 "displacement");
        v.number("max_density_ratio", max_density_ratio, Range::positive, "1",
                 "instability bound: rho/rho0 outside [1/r, r]");
        v.number("max_flight_a_cg", max_flight_a_cg, Range::positive, "a_CG",
                 "instability bound with drive.spring_axes leaving z out: how far the slider's "
                 "face may rise beyond the interface springs' range (12) in a hop (no spring in "
                 "range, the load bringing it back) before the run stops, exit 3: it has left "
                 "the substrate");
        v.number("max_energy_error", max_energy_error, Range::positive, "1",
                 "instability bound: the drift of the energy balance residual (dE - W) since "
                 "the first check, step n0 = sqrt(10 / bound), over the budget's largest term so "
                 "far; or a fall of the internal energy below its start by more than this "
                 "fraction of that term; checked from step n0 on");
        v.boolean("skip_memory_check", skip_memory_check,
                  "start even if the memory estimate exceeds what this process may use");
    }
};

}  // namespace tribosph::integrate
