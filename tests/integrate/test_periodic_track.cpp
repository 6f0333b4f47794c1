// The periodic track along x (model.periodic_x): a slider started a whole number of a_CG further
// along the track gives the same time series to rounding (the substrate is invariant under that
// shift), a free periodic body conserves momentum and energy across the boundary, and every
// layout that contradicts the track is bad input naming its key.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/config_error.hpp"
#include "integrate/growth_probe.hpp"
#include "integrate/simulation.hpp"
#include "single_thread.hpp"

namespace {

using namespace tribosph;
using testing_support::SingleThread;

constexpr double a_cg_um = 0.855;  // N_l = 3000

/// N_l = 3000: a 6 × 4 × 3 slider on a 12 × 4 × 4 periodic track (L_x = 10.26 um, twice the
/// slider: a finite slider with two edges), the reference case's physics otherwise.
config::Config track_config(double offset_um) {
    config::Config c;
    c.model.n_l = 3000;
    c.model.periodic_x = true;
    c.model.slider_um = {6 * a_cg_um, 4 * a_cg_um, 3 * a_cg_um};
    c.model.substrate_um = {12 * a_cg_um, 4 * a_cg_um, 4 * a_cg_um};
    c.model.slider_x_offset_um = offset_um;
    return c;
}

/// The observables of each of `steps` steps, one column per quantity.
struct Series {
    static constexpr const char* names[] = {"F_fri",   "F_nor",    "cof",   "bottom_vx",
                                            "kinetic", "internal", "spring"};
    std::array<std::vector<double>, 7> columns;
};

Series run_series(const config::Config& c, int steps) {
    integrate::Simulation sim(c);
    Series s;
    for (int n = 0; n < steps; ++n) {
        sim.step();
        const auto o = sim.observe();
        const double row[] = {o.F_fri,   o.F_nor,    o.cof,   o.bottom_vx,
                              o.kinetic, o.internal, o.spring};
        for (std::size_t k = 0; k < s.columns.size(); ++k) s.columns[k].push_back(row[k]);
    }
    return s;
}

/// The largest deviation of a column of `x` from `y`'s over the largest magnitude of `y`'s.
double worst_relative(const Series& x, const Series& y, const char** column) {
    double worst = 0;
    for (std::size_t k = 0; k < y.columns.size(); ++k) {
        double scale = 0, d = 0;
        for (std::size_t n = 0; n < y.columns[k].size(); ++n) {
            scale = std::max(scale, std::abs(y.columns[k][n]));
            d = std::max(d, std::abs(x.columns[k][n] - y.columns[k][n]));
        }
        if (scale > 0 && d / scale >= worst) worst = d / scale, *column = Series::names[k];
    }
    return worst;
}

TEST(PeriodicTrack, ASliderStartedWholeACgFurtherGivesTheSameSeries) {
    const SingleThread one_thread;
    // 150 steps: 3.7 a_CG of sliding at 100 m/s, past the first stick-slip periods.
    constexpr int steps = 150;
    const Series base = run_series(track_config(0.0), steps);
    // One a_CG on; and ten, where the slider (cells 10 to 15) lies across the boundary from the
    // start. The sums run in another order, so the series agree to rounding, not bit for bit:
    // 1e-9 of each column's largest magnitude (measured: below 1e-12).
    for (const double cells : {1.0, 10.0}) {
        const Series shifted = run_series(track_config(cells * a_cg_um), steps);
        const char* column = "";
        const double worst = worst_relative(shifted, base, &column);
        std::printf("[ track ] shift %g a_CG: worst column %s, %.3e of its scale\n", cells, column,
                    worst);
        EXPECT_LT(worst, 1e-9) << "shift " << cells << " a_CG, column " << column;
    }
    // Half an a_CG on, the slider meets the substrate elsewhere in its lattice: another series.
    const Series half = run_series(track_config(0.5 * a_cg_um), steps);
    const char* column = "";
    EXPECT_GT(worst_relative(half, base, &column), 1e-3);
}

TEST(PeriodicTrack, AFreePeriodicBodyConservesMomentumAndEnergy) {
    const SingleThread one_thread;
    // Both bodies as long as the track (the slider periodic too), nothing fixed, no drive, no
    // dissipation, no interface, no load; random velocities that carry particles across x = 0.
    config::Config c = track_config(0.0);
    c.model.slider_um[0] = c.model.substrate_um[0];
    integrate::free_the_bodies(c);
    c.sph.u0_J_kg = 2e4;
    c.run.courant = 0.1;
    integrate::Simulation sim(c);
    particles::ParticleState start = sim.state();
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> kick(-20.0, 20.0);
    for (std::size_t i = 0; i < start.size(); ++i)
        start.vx[i] += 300.0 + kick(rng), start.vy[i] += kick(rng), start.vz[i] += kick(rng);
    sim.restore(start, 0);
    struct Totals {
        std::array<double, 3> momentum{};
        double scale = 0, kinetic = 0, energy = 0;  ///< scale: Σ m |v|
    };
    auto totals = [&] {
        const auto& s = sim.state();
        const auto& m = sim.tags().mass;
        Totals t;
        for (std::size_t i = 0; i < s.size(); ++i) {
            const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
            t.momentum[0] += m[i] * s.vx[i];
            t.momentum[1] += m[i] * s.vy[i];
            t.momentum[2] += m[i] * s.vz[i];
            t.scale += m[i] * std::sqrt(v2);
            t.kinetic += 0.5 * m[i] * v2;
            t.energy += 0.5 * m[i] * v2 + m[i] * s.u[i];
        }
        return t;
    };
    const Totals before = totals();
    for (int n = 0; n < 400; ++n) sim.step();
    const Totals after = totals();
    // The bodies travel 400 dt × 300 m/s ≈ 4 um of the 10.26 um track: the particles of its
    // last 4 um have crossed x = L_x.
    const double track = c.model.substrate_um[0] * 1e-6;
    const auto crossed = std::count_if(sim.state().x.begin(), sim.state().x.end(),
                                       [&](double x) { return x > track; });
    EXPECT_GT(static_cast<double>(crossed), 0.3 * static_cast<double>(sim.state().size()));
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(after.momentum[k], before.momentum[k], 1e-12 * before.scale) << "axis " << k;
    // Energy to the integrator's error at this Courant number (kinetic energy scale).
    std::printf("[ track ] free periodic bodies: energy change %.3e of the kinetic energy\n",
                (after.energy - before.energy) / before.kinetic);
    EXPECT_NEAR(after.energy, before.energy, 1e-3 * before.kinetic);
}

/// The configuration error of `c`, or "" if it builds.
std::string error_of(const config::Config& c) {
    try {
        integrate::Simulation sim(c);
    } catch (const config::ConfigError& e) {
        return e.what();
    }
    return "";
}

TEST(PeriodicTrack, LayoutsThatContradictTheTrackAreBadInput) {
    config::Config c = track_config(0.0);
    EXPECT_EQ(error_of(c), "");
    c.model.slider_um[0] = 13 * a_cg_um;  // longer than the track
    EXPECT_NE(error_of(c).find("model.slider_um"), std::string::npos) << error_of(c);
    EXPECT_NE(error_of(c).find("longer than the substrate"), std::string::npos);
    c.model.slider_um[0] = 10 * a_cg_um;  // its edges 2 a_CG apart across the wrap
    EXPECT_NE(error_of(c).find("its own back edge"), std::string::npos) << error_of(c);
    c = track_config(12 * a_cg_um);  // a start beyond the track
    EXPECT_NE(error_of(c).find("model.slider_x_offset_um"), std::string::npos) << error_of(c);
    c = track_config(0.0);
    c.model.substrate_um[0] = 12.5 * a_cg_um;  // not a whole number of a_CG
    EXPECT_NE(error_of(c).find("periodic track's length L_x"), std::string::npos) << error_of(c);
    c = track_config(0.0);
    c.model.substrate_um[0] = 7 * a_cg_um;  // shorter than twice the list radius (3.7 a_CG)
    c.model.slider_um[0] = 7 * a_cg_um;
    EXPECT_NE(error_of(c).find("model.periodic_x"), std::string::npos) << error_of(c);
}

TEST(PeriodicTrack, TheLayoutFollowsFromTheSizes) {
    config::Config c = track_config(0.0);
    EXPECT_EQ(integrate::Simulation(c).cg().layout, model::TrackLayout::finite_slider);
    c.model.slider_um[0] = c.model.substrate_um[0];
    EXPECT_EQ(integrate::Simulation(c).cg().layout, model::TrackLayout::periodic_slider);
    c.model.periodic_x = false;
    EXPECT_EQ(integrate::Simulation(c).cg().layout, model::TrackLayout::finite);
    EXPECT_STREQ(model::layout_name(model::TrackLayout::periodic_slider),
                 "periodic_track_periodic_slider");
}

}  // namespace
