#pragma once

// An elastic SPH block of one material and a velocity pulse through it (tests/sph/
// test_shear_wave.cpp, test_elastic_waves.cpp): the block of nx × ny × nz CG cells of spacing a
// (one body), a Gaussian pulse of one velocity component launched at rest, integrated with the
// kick–drift–kick leapfrog of SPEC §5, and the speed of its right-going peak on the central
// columns fitted by least squares.

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "integrate/leapfrog.hpp"
#include "neighbors/verlet_list.hpp"
#include "particles/particle_state.hpp"
#include "sph/sph_model.hpp"
#include "sph/sph_rates.hpp"

namespace tribosph::testing {

/// The lattice and material of a pulse block.
struct BlockSpec {
    int nx = 36, ny = 28, nz = 10;
    double a = 0;     ///< CG lattice spacing [m]
    double mass = 0;  ///< M_CG [kg]
    double rho0 = 0;  ///< initial density [kg/m³]
    sph::SphModel model;
    /// Uniaxial strain: the y and z velocities held at zero (rigid lubricated walls), so that a
    /// pulse of v_x runs at the bulk longitudinal speed instead of the plate's.
    bool uniaxial = false;
};

struct PulseBlock {
    BlockSpec spec;
    particles::ParticleState s;
    particles::ParticleTags t;
    particles::DerivedFields d;
    particles::Rates r;
    neighbors::VerletList list;
    double skin = 0;

    explicit PulseBlock(const BlockSpec& b) : spec(b) {
        const auto n = static_cast<std::size_t>(b.nx * b.ny * b.nz);
        s.resize(n);
        d.resize(n);
        r.resize(n);
        t.mass.assign(n, b.mass);
        t.body.assign(n, particles::Body::substrate);
        t.fixed.assign(n, 0);
        t.layer.assign(n, 0);
        t.own_all();
        for (int k = 0; k < b.nz; ++k)
            for (int j = 0; j < b.ny; ++j)
                for (int i = 0; i < b.nx; ++i) {
                    const std::size_t p = index(i, j, k);
                    s.x[p] = (i + 0.5) * b.a, s.y[p] = (j + 0.5) * b.a, s.z[p] = (k + 0.5) * b.a;
                    s.rho[p] = b.rho0;
                    t.layer[p] = k;
                }
        t.x0 = s.x, t.y0 = s.y, t.z0 = s.z;
        skin = 0.1 * b.model.eta * std::cbrt(b.mass / b.rho0);
    }

    std::size_t index(int i, int j, int k) const {
        return static_cast<std::size_t>((k * spec.ny + j) * spec.nx + i);
    }

    void evaluate() {
        sph::update_derived_fields(spec.model, s, t, d);
        const double kh = spec.model.kappa * *std::max_element(d.h.begin(), d.h.end());
        if (list.needs_rebuild(s, t, kh)) list.build(s, t, kh, skin, spec.model.cross_body);
        sph::compute_sph_rates(spec.model, s, t, d, list, r);
        if (spec.uniaxial)
            for (std::size_t p = 0; p < s.size(); ++p) r.ay[p] = r.az[p] = 0.0;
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

    /// The velocity component that carries the pulse: v_x (longitudinal) or v_y (shear).
    const particles::Field& carrier(bool longitudinal) const { return longitudinal ? s.vx : s.vy; }

    /// The mean carried velocity over the central 2 × 2 columns (interior in y and z), per x cell.
    std::vector<double> centre_profile(bool longitudinal) const {
        std::vector<double> prof(static_cast<std::size_t>(spec.nx), 0.0);
        const auto& v = carrier(longitudinal);
        for (int i = 0; i < spec.nx; ++i) {
            for (int j = spec.ny / 2 - 1; j <= spec.ny / 2; ++j)
                for (int k = spec.nz / 2 - 1; k <= spec.nz / 2; ++k)
                    prof[static_cast<std::size_t>(i)] += v[index(i, j, k)];
            prof[static_cast<std::size_t>(i)] /= 4.0;
        }
        return prof;
    }
};

/// Position (in x) and height of the largest maximum of the profile among cells i_min … i_max,
/// refined by a parabola through log v at the three cells around it (exact for a Gaussian).
struct Peak {
    double x, v;
};

inline Peak find_peak(const std::vector<double>& prof, int i_min, int i_max, double a) {
    int best = i_min;
    for (int i = i_min; i <= i_max; ++i)
        if (prof[static_cast<std::size_t>(i)] > prof[static_cast<std::size_t>(best)]) best = i;
    best = std::clamp(best, 1, static_cast<int>(prof.size()) - 2);
    const auto at = [&](int i) {
        return std::log(std::max(prof[static_cast<std::size_t>(i)], 1e-300));
    };
    const double l = at(best - 1), c = at(best), r = at(best + 1);
    const double denom = l - 2 * c + r;
    const double off = denom < 0 ? 0.5 * (l - r) / denom : 0.0;
    return {(best + 0.5 + off) * a, std::exp(c - 0.25 * (l - r) * off)};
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

/// A Gaussian pulse of the carried velocity, v0 exp(−((x − x_c)/w)²), in the block at rest; its
/// right-going peak fitted between the times its travel at `speed` is t1 and t2 (in a); the step
/// is Courant number 0.2 on `speed`.
inline PulseRun run_pulse(const BlockSpec& spec, bool longitudinal, double speed, double width_a,
                          double t1_a, double t2_a) {
    PulseBlock b(spec);
    const double a = spec.a, v0 = 1.0, width = width_a * a, x_c = 10.5 * a;
    auto& v = longitudinal ? b.s.vx : b.s.vy;
    for (std::size_t p = 0; p < b.s.size(); ++p) {
        const double q = (b.s.x[p] - x_c) / width;
        v[p] = v0 * std::exp(-q * q);
    }
    b.evaluate();
    PulseRun out;
    out.dt = 0.2 * b.d.h[0] / speed;
    const double t1 = t1_a * a / speed, t2 = t2_a * a / speed;
    const int i_c = static_cast<int>(x_c / a);
    std::vector<double> ts, xs;
    while (b.s.time < t2 - 0.5 * out.dt) {
        b.step(out.dt);
        ++out.steps;
        if (b.s.time < t1 - 0.5 * out.dt) continue;
        const Peak pk = find_peak(b.centre_profile(longitudinal), i_c + 2, spec.nx - 2, a);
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

}  // namespace tribosph::testing
