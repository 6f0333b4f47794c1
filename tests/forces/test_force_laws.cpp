// Hand-computed checks of the external and interface force laws, paper eqs. (10)–(12), and of the
// drivers that apply them (forces::InterfaceSprings, forces::add_external_accelerations) on
// 2–5 hand-placed particles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "forces/external_forces.hpp"
#include "forces/force_laws.hpp"
#include "forces/force_model.hpp"
#include "forces/interface_springs.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::forces {
namespace {

using particles::Body;

constexpr double kRel = 1e-13;  // relative tolerance for closed-form values

/// |a - b| <= rel * max(|b|, floor): a relative comparison that also works near zero.
void expect_close(double a, double b, double rel = kRel, double floor = 0.0) {
    EXPECT_NEAR(a, b, rel * std::max(std::abs(b), floor)) << "got " << a << ", expected " << b;
}

// ---------------------------------------------------------------------------------------------
// Eq. (12): F_int,ij^α = −k_α (r − h) r_ij^α / r for 0 < r < h, else 0.

TEST(InterfaceSpringLaw, InsideRangeHandValues) {
    // r_ij = (1, 2, 2) -> r = 3; h = 4: −(r − h)/r = 1/3, so F = (k_x/3, 2 k_y/3, 2 k_z/3).
    const Vec3 f = interface_spring_force({1.0, 2.0, 3.0}, 4.0, 1.0, 2.0, 2.0);
    expect_close(f[0], 1.0 / 3.0);
    expect_close(f[1], 4.0 / 3.0);
    expect_close(f[2], 2.0);
}

TEST(InterfaceSpringLaw, ReferenceStiffnessSiUnits) {
    // Reference springs: k_x = 0.2 K = 0.0102 N/m, k_y = k_z = 0.1 k_x = 0.00102 N/m.
    // r_ij = (0.3, 0, 0.4) µm -> r = 0.5 µm; h = 1 µm: −(r − h)/r = 1, F = k ⊙ r_ij.
    const Vec3 k{0.0102, 0.00102, 0.00102};
    const Vec3 f = interface_spring_force(k, 1e-6, 0.3e-6, 0.0, 0.4e-6);
    expect_close(f[0], 0.0102 * 0.3e-6);  // 3.06e-9 N
    EXPECT_DOUBLE_EQ(f[1], 0.0);
    expect_close(f[2], 0.00102 * 0.4e-6);  // 4.08e-10 N
}

TEST(InterfaceSpringLaw, ExactlyZeroAtRangeAndBeyond) {
    const Vec3 k{1.0, 2.0, 3.0};
    // r = 3 exactly (1, 2, 2), h = 3: the spring is relaxed (r − h = 0) and out of range.
    const Vec3 at = interface_spring_force(k, 3.0, 1.0, 2.0, 2.0);
    for (double c : at) EXPECT_EQ(c, 0.0);
    for (double h : {2.999999, 2.0, 0.5}) {
        const Vec3 beyond = interface_spring_force(k, h, 1.0, 2.0, 2.0);
        for (double c : beyond) EXPECT_EQ(c, 0.0) << "h = " << h;
    }
    // Coincident particles (r = 0) give no force rather than NaN.
    const Vec3 zero = interface_spring_force(k, 3.0, 0.0, 0.0, 0.0);
    for (double c : zero) EXPECT_EQ(c, 0.0);
}

TEST(InterfaceSpringLaw, ContinuousAtRange) {
    // Just inside h the force magnitude is k (h − r), i.e. it goes to zero continuously.
    const double h = 1e-6, r = h * (1.0 - 1e-6);
    const Vec3 f = interface_spring_force({2.0, 2.0, 2.0}, h, 0.0, 0.0, r);
    expect_close(f[2], 2.0 * (h - r), 1e-9);
    EXPECT_LT(f[2], 1e-11 * 2.0);
}

TEST(InterfaceSpringLaw, RepulsiveAlongSeparation) {
    // The force on i points from j to i (sign of each component = sign of r_ij), for every
    // octant, and pushing i closer to j makes it stronger.
    const Vec3 k{0.3, 0.2, 0.1};
    for (int sx : {-1, 1})
        for (int sy : {-1, 1})
            for (int sz : {-1, 1}) {
                const Vec3 f = interface_spring_force(k, 1.0, 0.2 * sx, 0.3 * sy, 0.4 * sz);
                EXPECT_GT(f[0] * sx, 0.0);
                EXPECT_GT(f[1] * sy, 0.0);
                EXPECT_GT(f[2] * sz, 0.0);
            }
    const Vec3 near = interface_spring_force(k, 1.0, 0.0, 0.0, 0.2);
    const Vec3 far = interface_spring_force(k, 1.0, 0.0, 0.0, 0.6);
    expect_close(near[2], 0.1 * 0.8);
    expect_close(far[2], 0.1 * 0.4);
}

TEST(InterfaceSpringLaw, AnisotropicComponentsScaleIndependently) {
    // F^α(k) = k_α · F^α(1, 1, 1): each stiffness scales only its own component.
    const double h = 2.5, dx = 0.7, dy = -1.1, dz = 1.3;
    const Vec3 unit = interface_spring_force({1.0, 1.0, 1.0}, h, dx, dy, dz);
    const Vec3 k{0.0102, 0.00051, 0.00204};
    const Vec3 f = interface_spring_force(k, h, dx, dy, dz);
    for (int a = 0; a < 3; ++a) expect_close(f[a], k[a] * unit[a]);
    // Doubling k_z alone doubles F^z and leaves F^x, F^y unchanged.
    const Vec3 f2 = interface_spring_force({k[0], k[1], 2.0 * k[2]}, h, dx, dy, dz);
    expect_close(f2[0], f[0]);
    expect_close(f2[1], f[1]);
    expect_close(f2[2], 2.0 * f[2]);
    // Anisotropic k: not central (F × r_ij ≠ 0).
    const double cross_x = f[1] * dz - f[2] * dy;
    EXPECT_GT(std::abs(cross_x), 1e-3 * std::abs(f[1] * dz));
}

TEST(InterfaceSpringLaw, IsotropicEqualsCentralFormula) {
    // With k_x = k_y = k_z = k the law is the central spring F = k (h − r) r̂_ij.
    const double k = 0.0102, h = 1.1e-6;
    const double dx = 0.31e-6, dy = -0.27e-6, dz = 0.62e-6;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const Vec3 f = interface_spring_force({k, k, k}, h, dx, dy, dz);
    const double mag = k * (h - r);
    expect_close(f[0], mag * dx / r);
    expect_close(f[1], mag * dy / r);
    expect_close(f[2], mag * dz / r);
    // Central: F × r_ij = 0 to round-off.
    const double scale = std::abs(mag) * r;
    EXPECT_NEAR(f[1] * dz - f[2] * dy, 0.0, 1e-15 * scale);
    EXPECT_NEAR(f[2] * dx - f[0] * dz, 0.0, 1e-15 * scale);
    EXPECT_NEAR(f[0] * dy - f[1] * dx, 0.0, 1e-15 * scale);
    // |F| = k (h − r)
    expect_close(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]), mag);
}

// ---------------------------------------------------------------------------------------------
// Eq. (10) and eq. (11).

TEST(DissipationLaw, HandValues) {
    // m = 2 kg, γ = 1000 1/s, V_dis = 100 m/s, v = (103, −2, 0.5) m/s:
    // F = −m γ (v − V x̂) = (−6000, 4000, −1000) N.
    const Vec3 f = dissipation_force(2.0, 1000.0, 100.0, 103.0, -2.0, 0.5);
    expect_close(f[0], -6000.0);
    expect_close(f[1], 4000.0);
    expect_close(f[2], -1000.0);
    // Substrate particle (V_dis = 0): F = −m γ v.
    const Vec3 g = dissipation_force(5.0076e-15, 1000.0, 0.0, 3.0, 0.0, -1.0);
    expect_close(g[0], -5.0076e-15 * 1000.0 * 3.0);
    expect_close(g[2], 5.0076e-15 * 1000.0);
    // Moving with the drive: no dissipation.
    const Vec3 z = dissipation_force(2.0, 1000.0, 100.0, 100.0, 0.0, 0.0);
    for (double c : z) EXPECT_EQ(c, 0.0);
}

TEST(PtSpringLaw, HandValues) {
    // K = 0.051 N/m, V t = 100 m/s · 1 ns = 0.1 µm, anchor (1, 2, 3) µm, x = (1.05, 1.9, 3.2) µm:
    // F = K (x0 + V t − x, y0 − y, z0 − z) = 0.051 · (0.05, 0.1, −0.2) µm.
    const Vec3 f = pt_spring_force(0.051, 1e-7, 1e-6, 2e-6, 3e-6, 1.05e-6, 1.9e-6, 3.2e-6);
    expect_close(f[0], 2.55e-9, 1e-9);
    expect_close(f[1], 5.1e-9, 1e-9);
    expect_close(f[2], -1.02e-8, 1e-9);
    // At the moving anchor the spring is relaxed.
    const Vec3 z = pt_spring_force(0.051, 1e-7, 1e-6, 2e-6, 3e-6, 1.1e-6, 2e-6, 3e-6);
    for (double c : z) EXPECT_NEAR(c, 0.0, 1e-22);
}

// ---------------------------------------------------------------------------------------------
// Drivers on hand-built particle sets.

/// A tiny hand-built system: particle fields are filled by the caller.
struct TinySystem {
    particles::ParticleState state;
    particles::ParticleTags tags;
    particles::DerivedFields derived;
    particles::Rates rates;

    explicit TinySystem(std::size_t n) {
        state.resize(n);
        derived.resize(n);
        rates.resize(n);
        tags.mass.assign(n, 1.0);
        tags.x0.assign(n, 0.0);
        tags.y0.assign(n, 0.0);
        tags.z0.assign(n, 0.0);
        tags.body.assign(n, Body::substrate);
        tags.layer.assign(n, 0);
        tags.fixed.assign(n, 0);
        tags.own_all();
    }
    void place(std::size_t i, double x, double y, double z) {
        state.x[i] = tags.x0[i] = x;
        state.y[i] = tags.y0[i] = y;
        state.z[i] = tags.z0[i] = z;
    }
};

ForceModel interface_model(Vec3 k, InterfaceRange range = InterfaceRange::pair_h, double a_cg = 0) {
    ForceModel m{};
    m.velocity = 100.0;
    m.K = 0.051;
    m.gamma_dis = 1000.0;
    m.k_interface = k;
    m.range = range;
    m.a_cg = a_cg;
    m.pair_a_cg = a_cg;
    m.load = 0.0;
    m.load_on_top_layer = false;
    return m;
}

constexpr double kA = 1e-6;  // lattice spacing of the hand-built layers [m]

/// Two slider-bottom particles (0, 1) above two substrate-top particles (2, 3) plus a slider
/// particle far away (4): which pairs are in range is decided by hand below.
TinySystem four_plus_one() {
    TinySystem t(5);
    t.place(0, 0.1 * kA, 0.05 * kA, 0.9 * kA);  // slider bottom, above particle 2
    t.place(1, 1.3 * kA, -0.1 * kA, 1.0 * kA);  // slider bottom, above particle 3
    t.place(2, 0.0, 0.0, 0.0);                  // substrate top
    t.place(3, 1.0 * kA, 0.0, 0.0);             // substrate top
    t.place(4, 5.0 * kA, 5.0 * kA, 1.0 * kA);   // slider bottom, nothing within range
    for (std::size_t i : {0u, 1u, 4u}) t.tags.body[i] = Body::slider;
    t.tags.slider_bottom = {0, 1, 4};
    t.tags.substrate_top = {2, 3};
    t.tags.slider_top = {0, 1, 4};
    return t;
}

TEST(InterfaceSprings, NewtonThirdLawAndContacts) {
    TinySystem t = four_plus_one();
    // h_i differ, so the pair range is h_ij = (h_i + h_j)/2.
    t.derived.h = {1.2 * kA, 1.25 * kA, 1.1 * kA, 1.3 * kA, 1.2 * kA};
    // Garbage in the interface rates must be overwritten, not added to.
    t.rates.fx_int.assign(5, 7.0);
    t.rates.fy_int.assign(5, 7.0);
    t.rates.fz_int.assign(5, 7.0);
    const Vec3 k{0.0102, 0.00102, 0.00204};
    InterfaceSprings springs;
    const std::size_t contacts =
        springs.apply(interface_model(k), t.state, t.tags, t.derived, t.rates);

    // By hand: r(0,2) = |(0.1, 0.05, 0.9)| = 0.9069 < h_02 = 1.15;
    //          r(0,3) = |(−0.9, 0.05, 0.9)| = 1.2738 > h_03 = 1.25 -> out;
    //          r(1,2) = |(1.3, −0.1, 1.0)| = 1.643 > 1.175 -> out;
    //          r(1,3) = |(0.3, −0.1, 1.0)| = 1.0488 < h_13 = 1.275; particle 4 touches nothing.
    EXPECT_EQ(contacts, 2u);

    auto pair = [&](int i, int j, double h) {
        return interface_spring_force(k, h, t.state.x[i] - t.state.x[j],
                                      t.state.y[i] - t.state.y[j], t.state.z[i] - t.state.z[j]);
    };
    const Vec3 f02 = pair(0, 2, 1.15 * kA);
    const Vec3 f13 = pair(1, 3, 1.275 * kA);
    // Hand value of one component: F_02^z = k_z (h − r) z/r.
    const double r02 = std::sqrt(0.01 + 0.0025 + 0.81) * kA;
    expect_close(f02[2], 0.00204 * (1.15 * kA - r02) * 0.9 * kA / r02, 1e-12);

    const particles::Field* f[3] = {&t.rates.fx_int, &t.rates.fy_int, &t.rates.fz_int};
    for (int a = 0; a < 3; ++a) {
        const double scale = std::abs(f02[a]) + std::abs(f13[a]);
        EXPECT_NEAR((*f[a])[0], f02[a], 1e-14 * scale) << "component " << a;
        EXPECT_NEAR((*f[a])[1], f13[a], 1e-14 * scale) << "component " << a;
        EXPECT_NEAR((*f[a])[2], -f02[a], 1e-14 * scale) << "component " << a;
        EXPECT_NEAR((*f[a])[3], -f13[a], 1e-14 * scale) << "component " << a;
        EXPECT_EQ((*f[a])[4], 0.0) << "component " << a;
        double sum = 0;
        for (double v : *f[a]) sum += v;
        EXPECT_NEAR(sum, 0.0, 1e-15 * scale) << "Newton's third law, component " << a;
    }
    // Repulsive: the slider particles are pushed up, the substrate particles down.
    EXPECT_GT(t.rates.fz_int[0], 0.0);
    EXPECT_LT(t.rates.fz_int[2], 0.0);
}

TEST(InterfaceSprings, ACgRangeAndManyToOne) {
    // Three slider-bottom particles around one substrate-top particle; range a_CG = 1 µm.
    TinySystem t(4);
    t.place(0, 0.0, 0.0, 0.0);             // substrate top
    t.place(1, 0.0, 0.0, 0.8 * kA);        // r = 0.8
    t.place(2, 1.0 * kA, 0.0, 0.0);        // r = a_CG exactly -> out of range
    t.place(3, -0.3 * kA, 0.4 * kA, 0.0);  // r = 0.5
    for (std::size_t i : {1u, 2u, 3u}) t.tags.body[i] = Body::slider;
    t.tags.slider_bottom = {1, 2, 3};
    t.tags.substrate_top = {0};
    t.tags.slider_top = {1, 2, 3};
    t.derived.h.assign(4, 5.0 * kA);  // ignored with the a_CG range
    const Vec3 k{0.0102, 0.00102, 0.00102};
    InterfaceSprings springs;
    const auto contacts = springs.apply(interface_model(k, InterfaceRange::a_cg, 1.0 * kA), t.state,
                                        t.tags, t.derived, t.rates);
    EXPECT_EQ(contacts, 2u);
    // Particle 1: r = 0.8 along z: F = (0, 0, k_z · 0.2 µm).
    EXPECT_EQ(t.rates.fx_int[1], 0.0);
    expect_close(t.rates.fz_int[1], 0.00102 * 0.2e-6, 1e-12);
    // Particle 2 at r = a_CG: nothing.
    EXPECT_EQ(t.rates.fx_int[2], 0.0);
    EXPECT_EQ(t.rates.fz_int[2], 0.0);
    // Particle 3: r = 0.5, −(r − h)/r = 1: F = (k_x · −0.3, k_y · 0.4, 0) µm.
    expect_close(t.rates.fx_int[3], -0.0102 * 0.3e-6, 1e-12);
    expect_close(t.rates.fy_int[3], 0.00102 * 0.4e-6, 1e-12);
    // The substrate particle takes minus the sum.
    expect_close(t.rates.fx_int[0], 0.0102 * 0.3e-6, 1e-12);
    expect_close(t.rates.fy_int[0], -0.00102 * 0.4e-6, 1e-12);
    expect_close(t.rates.fz_int[0], -0.00102 * 0.2e-6, 1e-12);
}

TEST(InterfaceSprings, IndependentOfParticleOrder) {
    // Same physical configuration, particles stored in reverse order: same forces per particle.
    TinySystem a = four_plus_one();
    a.derived.h = {1.2 * kA, 1.25 * kA, 1.1 * kA, 1.3 * kA, 1.2 * kA};
    TinySystem b(5);
    const int perm[5] = {4, 3, 2, 1, 0};  // b index of a's particle i
    for (int i = 0; i < 5; ++i) {
        b.place(perm[i], a.state.x[i], a.state.y[i], a.state.z[i]);
        b.tags.body[perm[i]] = a.tags.body[i];
        b.derived.h[perm[i]] = a.derived.h[i];
    }
    b.tags.slider_bottom = {static_cast<std::uint32_t>(perm[4]),
                            static_cast<std::uint32_t>(perm[1]),
                            static_cast<std::uint32_t>(perm[0])};
    b.tags.substrate_top = {static_cast<std::uint32_t>(perm[3]),
                            static_cast<std::uint32_t>(perm[2])};
    b.tags.slider_top = b.tags.slider_bottom;
    const Vec3 k{0.0102, 0.00102, 0.00102};
    InterfaceSprings sa, sb;
    EXPECT_EQ(sa.apply(interface_model(k), a.state, a.tags, a.derived, a.rates),
              sb.apply(interface_model(k), b.state, b.tags, b.derived, b.rates));
    for (int i = 0; i < 5; ++i) {
        EXPECT_NEAR(a.rates.fx_int[i], b.rates.fx_int[perm[i]], 1e-24);
        EXPECT_NEAR(a.rates.fy_int[i], b.rates.fy_int[perm[i]], 1e-24);
        EXPECT_NEAR(a.rates.fz_int[i], b.rates.fz_int[perm[i]], 1e-24);
    }
}

TEST(ExternalAccelerations, SumOfDissipationSpringLoadAndInterface) {
    // Particle 0: slider (loaded, spring, dissipation toward V); 1: slider; 2: free substrate
    // (dissipation toward 0 only); 3: fixed substrate (no acceleration at all).
    TinySystem t(4);
    t.place(0, 1e-6, 1e-6, 2e-6);
    t.place(1, 2e-6, 1e-6, 2e-6);
    t.place(2, 1e-6, 1e-6, 0.5e-6);
    t.place(3, 2e-6, 1e-6, 0.5e-6);
    t.tags.body[0] = t.tags.body[1] = Body::slider;
    t.tags.fixed[3] = 1;
    t.tags.mass = {2e-15, 2e-15, 3e-15, 3e-15};
    t.tags.slider_bottom = {0, 1};
    t.tags.substrate_top = {2, 3};
    t.tags.slider_top = {0, 1};
    t.state.time = 1e-9;  // anchor moved by V t = 0.1 µm
    t.state.x[0] += 0.05e-6;
    t.state.z[0] -= 0.02e-6;
    t.state.vx = {101.0, 99.0, 2.0, 5.0};
    t.state.vz = {0.5, 0.0, -1.0, 5.0};
    t.rates.fx_int = {1e-9, 0.0, -1e-9, 0.0};
    t.rates.fz_int = {2e-9, 0.0, -2e-9, 0.0};
    t.rates.ax = {1.0, 2.0, 3.0, 4.0};  // SPH part already there: must be added to
    ForceModel m = interface_model({0, 0, 0});
    m.load = 1e-7;  // 0.1 µN over the two slider particles
    distribute_load(m, t.tags);
    add_external_accelerations(m, t.state, t.tags, t.rates);

    // Particle 0, by hand:
    //   F_x = −m γ (101 − 100) + K (0.1 − 0.05) µm + 1 nN = −2e-12 + 2.55e-9 + 1e-9
    //   F_z = −m γ 0.5 + K (0.02 µm) − 0.05 µN + 2 nN = −1e-12 + 1.02e-9 − 5e-8 + 2e-9
    const double fx0 = -2e-15 * 1000.0 * 1.0 + 0.051 * 0.05e-6 + 1e-9;
    const double fz0 = -2e-15 * 1000.0 * 0.5 + 0.051 * 0.02e-6 - 5e-8 + 2e-9;
    expect_close(t.rates.ax[0], 1.0 + fx0 / 2e-15, 1e-12);
    expect_close(t.rates.az[0], fz0 / 2e-15, 1e-12);
    // Particle 1: F_x = −m γ (99 − 100) + K · 0.1 µm; F_z = −L/2.
    expect_close(t.rates.ax[1], 2.0 + (2e-15 * 1000.0 + 0.051 * 0.1e-6) / 2e-15, 1e-12);
    expect_close(t.rates.az[1], -5e-8 / 2e-15, 1e-12);
    // Particle 2 (substrate): only dissipation toward rest and the interface force, no spring.
    expect_close(t.rates.ax[2], 3.0 + (-3e-15 * 1000.0 * 2.0 - 1e-9) / 3e-15, 1e-12);
    expect_close(t.rates.az[2], (3e-15 * 1000.0 - 2e-9) / 3e-15, 1e-12);
    // Particle 3: fixed.
    EXPECT_EQ(t.rates.ax[3], 0.0);
    EXPECT_EQ(t.rates.az[3], 0.0);
    EXPECT_EQ(m.loaded_count, 2u);
}

TEST(ExternalAccelerations, LoadOnTopLayerOnly) {
    // Two-layer slider: particle 0 (layer 0, bottom), 1 (layer 1, top). Load on the top layer.
    TinySystem t(2);
    t.place(0, 0.0, 0.0, 1e-6);
    t.place(1, 0.0, 0.0, 2e-6);
    t.tags.body = {Body::slider, Body::slider};
    t.tags.layer = {0, 1};
    t.tags.slider_bottom = {0};
    t.tags.slider_top = {1};
    t.state.vx = {100.0, 100.0};
    ForceModel m = interface_model({0, 0, 0});
    m.load = 1e-7;
    m.load_on_top_layer = true;
    distribute_load(m, t.tags);
    add_external_accelerations(m, t.state, t.tags, t.rates);
    EXPECT_EQ(m.loaded_count, 1u);
    EXPECT_NEAR(t.rates.az[0], 0.0, 1e-30);
    expect_close(t.rates.az[1], -1e-7 / 1.0);
}

}  // namespace
}  // namespace tribosph::forces
