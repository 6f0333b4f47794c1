// forces::equilibrium_lift (drive.slider_start_height = "equilibrium") on hand-built layers: one
// slider particle above a row of substrate particles a apart, against the force balance
// k_z-spring (12) = K δ + L solved by hand (at rest) and with the interface force averaged over
// one lattice spacing by quadrature (sliding).
#include <gtest/gtest.h>

#include <cmath>

#include "config/config_error.hpp"
#include "forces/equilibrium_height.hpp"
#include "forces/external_forces.hpp"

namespace tribosph::forces {
namespace {

constexpr double kA = 1e-6;      // lattice spacing a_CG [m]
constexpr double kH = 1.2 * kA;  // interface range h [m]
constexpr double kGap = kA;      // initial gap [m]
constexpr double kK = 0.05;      // drive spring K [N/m]
constexpr double kKz = 2.0;      // k_z [N/m]
constexpr int kRow = 9;          // substrate particles at x = (i − 4) a
constexpr double kLoad = 1e-8;   // [N]

/// Particle 0: the slider (its own lowest layer) at x = 0, z = gap; 1…kRow: the substrate's top
/// layer at z = 0.
struct Layers {
    particles::ParticleState s;
    particles::ParticleTags t;
    ForceModel m{};

    Layers() {
        const std::size_t n = kRow + 1;
        s.resize(n);
        t.mass.assign(n, 1e-15);
        t.body.assign(n, particles::Body::substrate);
        t.body[0] = particles::Body::slider;
        t.layer.assign(n, 9);
        t.layer[0] = 0;
        t.fixed.assign(n, 0);
        s.z[0] = kGap;
        for (int i = 0; i < kRow; ++i) s.x[i + 1] = (i - kRow / 2) * kA;
        t.x0 = s.x, t.y0 = s.y, t.z0 = s.z;
        t.slider_bottom = {0};
        for (std::uint32_t j = 1; j < n; ++j) t.substrate_top.push_back(j);
        t.own_all();
        m.velocity = 1.0;
        m.K = kK;
        m.k_interface = {10.0, 1.0, kKz};
        m.a_cg = kA;
        m.load = kLoad;
        distribute_load(m, t);
    }
};

TEST(EquilibriumLift, AtRestBalancesTheSpringBelow) {
    // Directly above a substrate particle only that pair is in range (the next is
    // sqrt(a² + g²) > h away): k_z (h − g − δ) = K δ + L.
    const Layers l;
    const double lift = equilibrium_lift(l.m, l.s, l.t, l.s, l.t, kH, Balance::at_rest);
    EXPECT_NEAR(lift, (kKz * (kH - kGap) - kLoad) / (kKz + kK), 1e-12 * kA);
    EXPECT_GT(lift, 0.0);  // the interface pushes harder than the load: the slider rises
}

TEST(EquilibriumLift, SlidingBalancesTheAverageOverOneSpacing) {
    // Averaged over x-shifts in [0, a): with w = sqrt(h² − g²),
    //   <F_z>(g) = (1/a) ∫ k_z (h − r) g / r dX = (2 k_z g / a) (h ln((w + h)/g) − w).
    const Layers l;
    const double lift = equilibrium_lift(l.m, l.s, l.t, l.s, l.t, kH, Balance::sliding);
    const double g = kGap + lift, w = std::sqrt(kH * kH - g * g);
    const double average = 2.0 * kKz * g / kA * (kH * std::log((w + kH) / g) - w);
    const double scale = kKz * (kH - kGap);
    EXPECT_NEAR(average - kK * lift - kLoad, 0.0, 1e-3 * scale);  // 64-point average
    // Less overlap on average than directly above a particle: a smaller lift.
    EXPECT_LT(lift, equilibrium_lift(l.m, l.s, l.t, l.s, l.t, kH, Balance::at_rest));
    EXPECT_GT(lift, 0.0);
}

TEST(EquilibriumLift, AHeavyLoadPressesTheSliderDown) {
    Layers l;
    l.m.load = 2.0 * kKz * (kH - kGap);
    const double lift = equilibrium_lift(l.m, l.s, l.t, l.s, l.t, kH, Balance::at_rest);
    EXPECT_NEAR(lift, (kKz * (kH - kGap) - l.m.load) / (kKz + kK), 1e-12 * kA);
    EXPECT_LT(lift, 0.0);
}

TEST(EquilibriumLift, NothingBalancesWithoutASpringOrALoad) {
    Layers l;
    l.m.K = 0.0;
    l.m.load = 0.0;  // the interface pushes the slider up whatever its height
    EXPECT_THROW(equilibrium_lift(l.m, l.s, l.t, l.s, l.t, kH, Balance::at_rest),
                 config::ConfigError);
}

}  // namespace
}  // namespace tribosph::forces
