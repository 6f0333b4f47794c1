// A transverse (shear) pulse in an elastic SPH block travels at c_s = sqrt(μ/ρ0) (paper eq. 7
// with eqs. 1–3, 8–9; SPEC §3), integrated with the kick–drift–kick leapfrog of SPEC §5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <utility>
#include <vector>

#include "integrate/leapfrog.hpp"
#include "neighbors/verlet_list.hpp"
#include "particles/particle_state.hpp"
#include "sph/sph_model.hpp"
#include "sph/sph_params.hpp"
#include "sph/sph_rates.hpp"

namespace integrate = tribosph::integrate;
namespace neighbors = tribosph::neighbors;
namespace particles = tribosph::particles;
namespace sph = tribosph::sph;

static constexpr double kA = 3000 * 2.85e-10;  // a_CG at N_l = 3000
static constexpr double kMass = 2.0 * 3000.0 * 3000.0 * 3000.0 * 55.845e-3 / 6.02214076e23;
static constexpr double kRho0 = 7860.0;
static constexpr double kMu = 52.5e9;

// Block of nx × ny × nz CG cells, one body: a plate with free z faces, which are traction-free
// for a plane shear wave running along x polarised along y (the plate's non-dispersive SH0
// mode, speed c_s). The y faces are not (σ_xy ≠ 0 there) and launch disturbances inwards, so
// the block is wide in y and the pulse is read on the central columns, 13.5 a from them.
// With the paper's EOS and u0 = 0 there is no bulk stiffness (p = 0), so longitudinal
// disturbances travel at sqrt(4/3) c_s.
static constexpr int kNx = 36, kNy = 28, kNz = 10;

struct Block {
    particles::ParticleState s;
    particles::ParticleTags t;
    particles::DerivedFields d;
    particles::Rates r;
    sph::SphModel m;
    neighbors::VerletList list;
    double skin = 0;

    std::size_t index(int i, int j, int k) const {
        return static_cast<std::size_t>((k * kNy + j) * kNx + i);
    }

    void evaluate() {
        sph::update_derived_fields(m, s, t, d);
        const double kh = m.kappa * *std::max_element(d.h.begin(), d.h.end());
        if (list.needs_rebuild(s, t, kh)) list.build(s, t, kh, skin, m.cross_body);
        sph::compute_sph_rates(m, s, t, d, list, r);
    }

    /// One kick–drift–kick step as in integrate::Simulation::step (no external forces).
    void step(double dt) {
        particles::ParticleState half;
        integrate::kick(s, r, t, 0.5 * dt, true);
        integrate::drift(s, t, dt);
        integrate::kick_into(s, r, t, 0.5 * dt, true, half);  // predicted full-step fields
        integrate::swap_kicked_fields(s, half);
        s.time += dt;
        evaluate();
        integrate::swap_kicked_fields(s, half);
        integrate::kick(s, r, t, 0.5 * dt, true);
        integrate::project_traceless(s);
    }
};

static Block make_block() {
    Block b;
    // The paper's EOS with u0 = 0: p = 0, the pulse is held by the shear modulus alone.
    b.m = sph::SphModel::from(sph::SphParams{}, kMu * 1e-9, kRho0 * 1e-3);
    const std::size_t n = static_cast<std::size_t>(kNx * kNy * kNz);
    b.s.resize(n);
    b.d.resize(n);
    b.r.resize(n);
    b.t.mass.assign(n, kMass);
    b.t.body.assign(n, particles::Body::substrate);
    b.t.fixed.assign(n, 0);
    b.t.layer.assign(n, 0);
    b.t.own_all();
    for (int k = 0; k < kNz; ++k)
        for (int j = 0; j < kNy; ++j)
            for (int i = 0; i < kNx; ++i) {
                const std::size_t p = b.index(i, j, k);
                b.s.x[p] = (i + 0.5) * kA, b.s.y[p] = (j + 0.5) * kA, b.s.z[p] = (k + 0.5) * kA;
                b.s.rho[p] = kRho0;
                b.t.layer[p] = k;
            }
    b.t.x0 = b.s.x, b.t.y0 = b.s.y, b.t.z0 = b.s.z;
    b.skin = 0.1 * b.m.eta * std::cbrt(kMass / kRho0);
    return b;
}

/// Mean v_y over the central 2 × 2 columns (j = 13, 14; k = 4, 5: interior in z), per x cell.
static std::vector<double> centre_profile(const Block& b) {
    std::vector<double> prof(kNx, 0.0);
    for (int i = 0; i < kNx; ++i) {
        for (int j = kNy / 2 - 1; j <= kNy / 2; ++j)
            for (int k = kNz / 2 - 1; k <= kNz / 2; ++k) prof[i] += b.s.vy[b.index(i, j, k)];
        prof[i] /= 4.0;
    }
    return prof;
}

/// Position (in x) and height of the largest maximum of the profile among cells i ≥ i_min,
/// refined by a parabola through log v at the three cells around it (exact for a Gaussian).
struct Peak {
    double x, v;
};

static Peak find_peak(const std::vector<double>& prof, int i_min, int i_max) {
    int best = i_min;
    for (int i = i_min; i <= i_max; ++i)
        if (prof[i] > prof[best]) best = i;
    best = std::clamp(best, 1, kNx - 2);
    const double l = std::log(std::max(prof[best - 1], 1e-300)), c = std::log(prof[best]),
                 r = std::log(std::max(prof[best + 1], 1e-300));
    const double denom = l - 2 * c + r;
    const double off = denom < 0 ? 0.5 * (l - r) / denom : 0.0;
    return {(best + 0.5 + off) * kA, std::exp(c - 0.25 * (l - r) * off)};
}

/// What a pulse run measured.
struct PulseRun {
    double speed = 0;                ///< least-squares slope of the right-going peak position x(t)
    double rms_residual = 0;         ///< of that fit [m]
    double v_first = 0, v_last = 0;  ///< peak height at the first and last fitted sample
    double x_first = 0, x_last = 0;  ///< peak position at the first and last fitted sample
    int steps = 0;
    double dt = 0;
};

/// Initial transverse velocity v_y = v0 exp(−((x − x_c)/w)²) in the block at rest; the peak
/// of the right-going half is fitted between the times its travel is t1 and t2 (in a / c_s).
static PulseRun run_pulse(double width_a, double t1_a, double t2_a) {
    Block b = make_block();
    const double c_s = std::sqrt(kMu / kRho0);
    const double v0 = 1.0, width = width_a * kA, x_c = 10.5 * kA;
    for (std::size_t p = 0; p < b.s.size(); ++p) {
        const double q = (b.s.x[p] - x_c) / width;
        b.s.vy[p] = v0 * std::exp(-q * q);
    }
    b.evaluate();
    PulseRun out;
    out.dt = 0.2 * b.d.h[0] / c_s;  // Courant number 0.2 on the shear speed (p = 0: c = 0)
    const double t1 = t1_a * kA / c_s, t2 = t2_a * kA / c_s;
    const int i_c = static_cast<int>(x_c / kA);
    std::vector<double> ts, xs;
    while (b.s.time < t2 - 0.5 * out.dt) {
        b.step(out.dt);
        ++out.steps;
        if (b.s.time < t1 - 0.5 * out.dt) continue;
        const Peak pk = find_peak(centre_profile(b), i_c + 2, kNx - 2);
        if (ts.empty()) out.v_first = pk.v, out.x_first = pk.x;
        out.v_last = pk.v, out.x_last = pk.x;
        ts.push_back(b.s.time);
        xs.push_back(pk.x);
    }
    const double n = static_cast<double>(ts.size());
    const double tm = std::accumulate(ts.begin(), ts.end(), 0.0) / n;
    const double xm = std::accumulate(xs.begin(), xs.end(), 0.0) / n;
    double stt = 0, stx = 0;
    for (std::size_t k = 0; k < ts.size(); ++k) {
        stt += (ts[k] - tm) * (ts[k] - tm);
        stx += (ts[k] - tm) * (xs[k] - xm);
    }
    out.speed = stx / stt;
    double res = 0;
    for (std::size_t k = 0; k < ts.size(); ++k) {
        const double e = xs[k] - (xm + out.speed * (ts[k] - tm));
        res += e * e;
    }
    out.rms_residual = std::sqrt(res / n);
    return out;
}

TEST(ShearWave, TransversePulseTravelsAtTheShearSpeed) {
    const double c_s = std::sqrt(kMu / kRho0);  // 2584 m/s
    // Pulse width 2.5 a; fitted while the right-going peak travels from 4 a to 10 a, i.e. after
    // the two halves have separated and before the left half reaches the x = 0 end or the
    // disturbance from the y faces (at <= 1.15 c_s) reaches the centre columns 13.5 a away.
    const PulseRun r = run_pulse(2.5, 4.0, 10.0);
    std::printf(
        "[ shear ] %d steps of %.4g s; peak %.3f a (v %.3f) -> %.3f a (v %.3f); speed %.1f m/s "
        "vs sqrt(mu/rho0) = %.1f m/s (%+.2f %%), fit residual %.3f a\n",
        r.steps, r.dt, r.x_first / kA, r.v_first, r.x_last / kA, r.v_last, r.speed, c_s,
        100 * (r.speed / c_s - 1), r.rms_residual / kA);
    EXPECT_NEAR(r.speed / c_s, 1.0, 0.05);
    EXPECT_LT(r.rms_residual, 0.1 * kA);  // the peak moves at a steady speed
    // Half the initial amplitude travels each way (less some dispersion of the short pulse).
    EXPECT_NEAR(r.v_first, 0.5, 0.1);
    EXPECT_NEAR(r.v_last, 0.5, 0.1);
}
