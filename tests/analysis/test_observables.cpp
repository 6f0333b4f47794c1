// Eqs. (13)–(15) and the energy/power observables on a hand-built 5-particle state.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/observables.hpp"
#include "forces/external_forces.hpp"
#include "forces/force_model.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::analysis {
namespace {

using particles::Body;

constexpr double kK = 0.051;   // N/m
constexpr double kV = 100.0;   // m/s
constexpr double kT = 1e-9;    // s: the anchors have moved by V t = 0.1 µm
constexpr double kMs = 2e-15;  // slider particle mass [kg]
constexpr double kMb = 3e-15;  // substrate particle mass [kg]
constexpr double kRel = 1e-10;

void expect_rel(double got, double want) {
    EXPECT_NEAR(got, want, kRel * std::abs(want)) << "got " << got << ", expected " << want;
}

/// 0, 1: slider bottom layer; 2: slider layer 1 (its top); 3: substrate top (free);
/// 4: substrate, fixed. Displacements d = x − (x0 + V t), y − y0, z − z0 in µm:
///   0: (−0.05, +0.02, −0.01)   1: (+0.10, 0, +0.03)   2: (+0.20, 0, 0)
struct Crafted {
    particles::ParticleState s;
    particles::ParticleTags t;
    particles::Rates r;
    forces::ForceModel m{};

    Crafted() {
        s.resize(5);
        r.resize(5);
        t.mass = {kMs, kMs, kMs, kMb, kMb};
        t.body = {Body::slider, Body::slider, Body::slider, Body::substrate, Body::substrate};
        t.layer = {0, 0, 1, 9, 0};
        t.fixed = {0, 0, 0, 0, 1};
        t.slider_bottom = {0, 1};
        t.slider_top = {2};
        t.substrate_top = {3};
        t.x0 = {1.0e-6, 2.0e-6, 1.5e-6, 1.0e-6, 2.0e-6};
        t.y0 = {1.0e-6, 1.0e-6, 1.0e-6, 1.0e-6, 1.0e-6};
        t.z0 = {3.0e-6, 3.0e-6, 4.0e-6, 2.0e-6, 1.0e-6};
        s.time = kT;
        const double off = kV * kT;
        const double d[3][3] = {
            {-0.05e-6, 0.02e-6, -0.01e-6}, {0.10e-6, 0.0, 0.03e-6}, {0.20e-6, 0.0, 0.0}};
        for (int i = 0; i < 3; ++i) {
            s.x[i] = t.x0[i] + off + d[i][0];
            s.y[i] = t.y0[i] + d[i][1];
            s.z[i] = t.z0[i] + d[i][2];
        }
        for (int i = 3; i < 5; ++i) s.x[i] = t.x0[i], s.y[i] = t.y0[i], s.z[i] = t.z0[i];
        s.vx = {101.0, 98.0, 100.0, 0.3, 0.0};
        s.vy = {0.5, 0.0, 0.0, 0.0, 0.0};
        s.vz = {-0.2, 0.1, 0.0, -0.4, 0.0};
        s.u = {10.0, 20.0, 0.0, 5.0, 7.0};
        s.rho.assign(5, 7860.0);
        // Interface forces (eq. 12) as InterfaceSprings would leave them.
        r.fx_int = {4e-9, -1e-9, 0.0, -3e-9, 0.0};
        r.fy_int = {1e-9, 0.0, 0.0, -1e-9, 0.0};
        r.fz_int = {4e-9, 5e-9, 0.0, -9e-9, 0.0};
        r.du_visc = {1.0, 2.0, 3.0, 4.0, 5.0};
        m.velocity = kV;
        m.K = kK;
        m.gamma_dis = 1000.0;
        m.k_interface = {0.2 * kK, 0.02 * kK, 0.02 * kK};
        m.range = forces::InterfaceRange::pair_h;
        m.a_cg = 0.855e-6;
        m.load = 1e-7;  // over the 3 slider particles
        m.load_on_top_layer = false;
        t.own_all();
        forces::distribute_load(m, t);
    }
};

TEST(Observables, FrictionNormalForceAndCoF) {
    Crafted c;
    const Observables o = observe(c.m, c.s, c.t, c.r);
    // (13) over the bottom layer only (particle 2 is not in it):
    //   spring: K (0.05 − 0.10) µm = −2.55e-9 N; interface: 4e-9 − 1e-9 = 3e-9 N
    expect_rel(o.F_fri_spring, -2.55e-9);
    expect_rel(o.F_fri_interface, 3e-9);
    expect_rel(o.F_fri, 4.5e-10);
    // (14): spring K (0.01 − 0.03) µm = −1.02e-9 N; interface 4e-9 + 5e-9 = 9e-9 N
    expect_rel(o.F_nor_spring, -1.02e-9);
    expect_rel(o.F_nor_interface, 9e-9);
    expect_rel(o.F_nor, 7.98e-9);
    // (15)
    expect_rel(o.cof, 4.5e-10 / 7.98e-9);  // 0.0563909774...
    EXPECT_NEAR(o.cof, 0.05639097744, 1e-10);
    // Mean x-velocity of the bottom layer: (101 + 98)/2
    expect_rel(o.bottom_vx, 99.5);
}

TEST(Observables, Energies) {
    Crafted c;
    const Observables o = observe(c.m, c.s, c.t, c.r);
    // Σ ½ m v² = 1e-15 (10201.29 + 9604.01 + 10000) + 1.5e-15 · 0.25
    expect_rel(o.kinetic, 2.9805675e-11);
    // Σ m u = 2e-15 (10 + 20) + 3e-15 (5 + 7)
    expect_rel(o.internal, 9.6e-14);
    // Σ ½ K |d|², |d|² = (0.003 + 0.0109 + 0.04) µm² over the slider particles
    expect_rel(o.spring, 0.5 * kK * 0.0539e-12);  // 1.37445e-15 J
}

TEST(Observables, Powers) {
    Crafted c;
    const Observables o = observe(c.m, c.s, c.t, c.r);
    // V Σ_slider F_spr^x = 100 · K (0.05 − 0.10 − 0.20) µm
    expect_rel(o.power_drive, -1.275e-6);
    // Σ F_dis · v (free particles): −mγ[(v_x − V_dis) v_x + v_y² + v_z²]
    //   0: −2e-12 · 101.29; 1: −2e-12 · (−195.99); 2: 0; 3: −3e-12 · 0.25
    expect_rel(o.power_dissipation, -2.0258e-10 + 3.9198e-10 - 7.5e-13);
    // −(L/3) Σ_slider v_z = −(1e-7/3)(−0.2 + 0.1)
    expect_rel(o.power_load, 1e-7 / 3.0 * 0.1);
    // Σ F_int · v: 0: 4e-9·101 + 1e-9·0.5 − 4e-9·0.2 = 4.037e-7; 1: −1e-9·98 + 5e-9·0.1 = −9.75e-8;
    //              3: −3e-9·0.3 + 9e-9·0.4 = 2.7e-9
    expect_rel(o.power_interface, 3.089e-7);
    // Σ m du_visc/dt = 2e-15 (1 + 2 + 3) + 3e-15 (4 + 5)
    expect_rel(o.power_viscosity, 3.9e-14);
}

TEST(Observables, LoadOnTopLayerPower) {
    Crafted c;
    c.m.load_on_top_layer = true;  // only particle 2 carries L
    forces::distribute_load(c.m, c.t);
    c.s.vz[2] = -0.5;
    const Observables o = observe(c.m, c.s, c.t, c.r);
    expect_rel(o.power_load, 1e-7 * 0.5);
}

TEST(Observables, ReadOnly) {
    Crafted c;
    const Crafted before;
    (void)observe(c.m, c.s, c.t, c.r);
    EXPECT_EQ(c.s.x, before.s.x);
    EXPECT_EQ(c.s.vx, before.s.vx);
    EXPECT_EQ(c.s.u, before.s.u);
    EXPECT_EQ(c.r.fx_int, before.r.fx_int);
    EXPECT_EQ(c.r.fz_int, before.r.fz_int);
    EXPECT_EQ(c.s.time, before.s.time);
}

TEST(Observables, ZeroSpringConstantGivesZeroSpringEnergy) {
    // drive.K_N_m = 0 is a valid configuration (Range::non_negative): no drive spring, so its
    // force, energy and power are zero, not NaN.
    Crafted c;
    c.m.K = 0.0;
    const Observables o = observe(c.m, c.s, c.t, c.r);
    EXPECT_EQ(o.spring, 0.0);
    EXPECT_EQ(o.F_fri_spring, 0.0);
    EXPECT_EQ(o.power_drive, 0.0);
    expect_rel(o.F_fri, 3e-9);
    expect_rel(o.F_nor, 9e-9);
}

TEST(Observables, SignConventionsAtRestAndDragged) {
    // Every particle at its moving anchor, no interface force: nothing is measured.
    Crafted c;
    for (int i = 0; i < 3; ++i) {
        c.s.x[i] = c.t.x0[i] + kV * kT;
        c.s.y[i] = c.t.y0[i];
        c.s.z[i] = c.t.z0[i];
    }
    c.r.fx_int.assign(5, 0.0);
    c.r.fy_int.assign(5, 0.0);
    c.r.fz_int.assign(5, 0.0);
    Observables o = observe(c.m, c.s, c.t, c.r);
    EXPECT_NEAR(o.F_fri, 0.0, 1e-22);
    EXPECT_NEAR(o.spring, 0.0, 1e-35);
    // The bottom layer lags 0.1 µm behind its anchors and sits 0.1 µm low: the springs pull it
    // forward (+x, F_fri > 0) and up (+z, F_nor > 0).
    for (int i = 0; i < 2; ++i) c.s.x[i] -= 0.1e-6, c.s.z[i] -= 0.1e-6;
    o = observe(c.m, c.s, c.t, c.r);
    expect_rel(o.F_fri, 2 * kK * 0.1e-6);
    expect_rel(o.F_nor, 2 * kK * 0.1e-6);
    expect_rel(o.cof, 1.0);
}

}  // namespace
}  // namespace tribosph::analysis
