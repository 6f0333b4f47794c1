// Total energy and momentum conservation of the SPH solid under each time integrator (SPEC §3
// eq. 3, §5: run.integrator) with every external and interface force switched off.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "config/config.hpp"
#include "integrate/growth_probe.hpp"
#include "integrate/simulation.hpp"
#include "single_thread.hpp"

namespace config = tribosph::config;
namespace integrate = tribosph::integrate;
namespace particles = tribosph::particles;

/// These systems have 192 particles: they run on one OpenMP thread.
using tribosph::testing_support::SingleThread;

/// N_l = 3000 (a_CG = 0.855 µm): a 4×4×4 slider on an 8×4×4 substrate, no drive, no
/// dissipation, no interface springs, no load, nothing fixed, slider at rest, u0 = 2e4 J/kg so
/// that the ideal-gas pressure p = 0.4 ρ0 u0 = 6.3e7 Pa is non-zero (with 1e5 J/kg the free
/// blocks expand past the density bound ρ0/2 of check_stability within 200 steps).
static config::Config isolated_config(const std::string& integrator, double courant,
                                      double u0 = 2e4) {
    config::Config c;
    c.model.n_l = 3000;
    c.model.slider_um = {3.42, 3.42, 3.42};
    c.model.substrate_um = {6.84, 3.42, 3.42};
    integrate::free_the_bodies(c);
    c.sph.u0_J_kg = u0;
    c.run.courant = courant;  // dt_ps = "auto": dt = C min h / c_max
    c.run.integrator = integrator;
    return c;
}

struct Totals {
    double kinetic = 0, internal = 0;
    std::array<double, 3> momentum{};
    double momentum_scale = 0;  ///< Σ m |v|
    double total() const { return kinetic + internal; }
};

static Totals totals(const integrate::Simulation& sim) {
    const auto& s = sim.state();
    const auto& m = sim.tags().mass;
    Totals t;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
        t.kinetic += 0.5 * m[i] * v2;
        t.internal += m[i] * s.u[i];
        t.momentum[0] += m[i] * s.vx[i];
        t.momentum[1] += m[i] * s.vy[i];
        t.momentum[2] += m[i] * s.vz[i];
        t.momentum_scale += m[i] * std::sqrt(v2);
    }
    return t;
}

class EnergyConservation : public testing::TestWithParam<const char*> {};

INSTANTIATE_TEST_SUITE_P(Integrators, EnergyConservation, testing::Values("kdk", "staggered"));

TEST_P(EnergyConservation, IsolatedBodiesConserveTotalEnergyAndMomentum) {
    const SingleThread one_thread;
    // Courant number 0.025 on c_max = c_L: the energy error over this run is 2.3e-5 KE_max for
    // kdk and 1.4e-5 for the staggered scheme (2.1e-4 while its energy rate took both
    // half-kicks' brackets at the step's end, first order at the large strains of these freely
    // expanding blocks: see EnergyErrorShrinksWithTheTimeStep).
    integrate::Simulation sim(isolated_config(GetParam(), 0.025));
    ASSERT_EQ(sim.state().size(), 64u + 128u);
    EXPECT_NEAR(sim.courant(), 0.025, 1e-9);

    // Random velocity perturbations of ±20 m/s per component.
    particles::ParticleState start = sim.state();
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> U(-20.0, 20.0);
    for (std::size_t i = 0; i < start.size(); ++i) {
        start.vx[i] = U(rng);
        start.vy[i] = U(rng);
        start.vz[i] = U(rng);
    }
    sim.restore(start, 0);

    const Totals t0 = totals(sim);
    const int steps = 600;
    double ke_max = t0.kinetic, worst_energy = 0, worst_momentum = 0, visc_heat = 0;
    for (int n = 0; n < steps; ++n) {
        sim.step();
        ASSERT_FALSE(sim.check_stability().has_value()) << *sim.check_stability();
        const Totals t = totals(sim);
        ke_max = std::max(ke_max, t.kinetic);
        worst_energy = std::max(worst_energy, std::abs(t.total() - t0.total()));
        for (int k = 0; k < 3; ++k)
            worst_momentum = std::max(worst_momentum, std::abs(t.momentum[k] - t0.momentum[k]));
        visc_heat += sim.observe().power_viscosity * sim.dt();
    }
    const Totals t1 = totals(sim);
    std::printf(
        "[ energy ] %d steps, dt = %.4g s (C = %.3f): KE %.4e -> %.4e J (max %.4e), "
        "U %.6e -> %.6e J, AV heat %.3e J\n",
        steps, sim.dt(), sim.courant(), t0.kinetic, t1.kinetic, ke_max, t0.internal, t1.internal,
        visc_heat);
    std::printf(
        "[ energy ] max |E - E0| / KE_max = %.3e, max |P - P0| / sum m|v| = %.3e, "
        "neighbour rebuilds %zu\n",
        worst_energy / ke_max, worst_momentum / t0.momentum_scale, sim.neighbour_rebuilds());
    // The solid does something: internal energy is exchanged with kinetic energy.
    EXPECT_GT(std::abs(t1.kinetic - t0.kinetic), 0.05 * t0.kinetic);
    EXPECT_LT(worst_energy, 1e-4 * ke_max);
    EXPECT_LT(worst_momentum, 1e-12 * t0.momentum_scale);
}

/// max |E − E0| / KE_max over `steps` steps from random x and z velocities of ±20 m/s.
static double energy_error(const std::string& integrator, double courant, int steps, double u0) {
    integrate::Simulation sim(isolated_config(integrator, courant, u0));
    particles::ParticleState start = sim.state();
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> U(-20.0, 20.0);
    for (std::size_t i = 0; i < start.size(); ++i) start.vx[i] = U(rng), start.vz[i] = U(rng);
    sim.restore(start, 0);
    const double e0 = totals(sim).total();
    double ke_max = totals(sim).kinetic, worst = 0;
    for (int n = 0; n < steps; ++n) {
        sim.step();
        const Totals t = totals(sim);
        ke_max = std::max(ke_max, t.kinetic);
        worst = std::max(worst, std::abs(t.total() - e0));
    }
    return worst / ke_max;
}

TEST_P(EnergyConservation, EnergyErrorShrinksWithTheTimeStep) {
    const SingleThread one_thread;
    const std::string integrator = GetParam();
    // Both schemes are second order: halving dt cuts the energy error over the same time ~4×
    // (a first-order slip somewhere in the step would give 2). Measured at C = 0.05 → 0.025
    // with p = 0 (u0 = 0, as in the paper's runs): kdk 5.9e-4 → 1.0e-4 (ratio 5.7), staggered
    // 3.6e-4 → 8.7e-5 (4.1). With u0 = 2e4 the blocks expand freely under their pressure
    // (strains of several %): kdk 8.8e-5 → 1.5e-5 (5.8), staggered 4.7e-5 → 9.2e-6 (5.1). The
    // staggered scheme's energy rate takes each half-kick's bracket at its own pair geometry
    // (x^n, h^n and x^{n+1}, h^{n+1}; 5.2e-5 → 1.2e-5 with that alone, the viscous heat then
    // booked with v^{n+1/2}); with the step's end for both halves it was 4.3e-4 → 2.0e-4
    // here (ratio 2.1: first order, ∝ dt × the strain made in the step), which is what let the
    // budgets of the stiff interface's impacts drift (REPRODUCTION.md, "Stick-slip map").
    const double coarse0 = energy_error(integrator, 0.05, 300, 0.0);
    const double fine0 = energy_error(integrator, 0.025, 600, 0.0);
    const double coarse = energy_error(integrator, 0.05, 300, 2e4);
    const double fine = energy_error(integrator, 0.025, 600, 2e4);
    std::printf(
        "[ energy ] %s: relative energy error, C = 0.05 -> 0.025: p = 0: %.3e -> %.3e "
        "(ratio %.2f); u0 = 2e4: %.3e -> %.3e (ratio %.2f)\n",
        integrator.c_str(), coarse0, fine0, coarse0 / fine0, coarse, fine, coarse / fine);
    EXPECT_GT(coarse0 / fine0, 3.0);
    EXPECT_LT(fine0, 2e-4);
    EXPECT_GT(coarse / fine, 3.0);
    EXPECT_LT(fine, 1e-4);
}

/// A run whose kinetic energy the artificial viscosity (5) takes: random velocities of
/// ±`amplitude` in every component, the linear EOS (a pressure that the heat does not raise) and
/// Monaghan's usual A = 1, B = 2 (10× and 20× the paper's). Returns the heat and the drift of the
/// total energy from the run's tenth to its end, with u less the heat it holds ahead of the
/// velocities: the staggered scheme books the heat of a^{n+1}'s viscous force for both
/// half-kicks about t^{n+1}, the second of which (dt/2 of the heat rate) comes in the next step;
/// the first half-kick with a^0 has no heat booked, which the start of the drift leaves out.
struct ViscousRun {
    double heat = 0, kinetic0 = 0, drift = 0;
};
static ViscousRun viscous_run(const std::string& integrator, double courant, int steps) {
    config::Config c = isolated_config(integrator, courant, 0.0);
    c.sph.eos = "linear";
    c.sph.av_A = 1.0, c.sph.av_B = 2.0;
    integrate::Simulation sim(c);
    particles::ParticleState start = sim.state();
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> U(-200.0, 200.0);
    for (std::size_t i = 0; i < start.size(); ++i)
        start.vx[i] = U(rng), start.vy[i] = U(rng), start.vz[i] = U(rng);
    sim.restore(start, 0);
    const double lead = integrator == "staggered" ? 0.5 * sim.dt() : 0.0;
    ViscousRun run;
    run.kinetic0 = totals(sim).kinetic;
    double reference = 0;
    for (int n = 0; n < steps; ++n) {
        sim.step();
        const double heat_rate = sim.observe().power_viscosity;
        run.heat += heat_rate * sim.dt();
        const double energy = totals(sim).total() - lead * heat_rate;
        if (n == steps / 10) reference = energy;
        if (n >= steps / 10) run.drift = std::max(run.drift, std::abs(energy - reference));
    }
    return run;
}

TEST_P(EnergyConservation, TheViscousHeatIsTheKineticEnergyItsForceTakes) {
    const SingleThread one_thread;
    const std::string integrator = GetParam();
    // Measured (drift / heat, C = 0.05 -> 0.025): kdk 1.3e-4 -> 3.5e-5 (3.5); staggered 1.4e-4 ->
    // 3.4e-5 (ratio 4.00), while with the heat booked with v^{n+1/2} only (without
    // complete_viscous_heat) it was 7.8e-4 -> 3.9e-4 (ratio 2.0: first order).
    const ViscousRun coarse = viscous_run(integrator, 0.05, 300);
    const ViscousRun fine = viscous_run(integrator, 0.025, 600);
    std::printf(
        "[ energy ] %s: AV heat %.3e J of KE0 %.3e J; energy drift / heat, C = 0.05 -> 0.025: "
        "%.3e -> %.3e (ratio %.2f)\n",
        integrator.c_str(), fine.heat, fine.kinetic0, coarse.drift / coarse.heat,
        fine.drift / fine.heat, coarse.drift / fine.drift);
    EXPECT_GT(fine.heat, 0.5 * fine.kinetic0);
    EXPECT_GT(coarse.drift / fine.drift, 3.0);
    EXPECT_LT(fine.drift, 1e-4 * fine.heat);
}
