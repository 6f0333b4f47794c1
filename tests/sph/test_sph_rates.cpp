// Tests of the SPH rate evaluation (sph::compute_sph_rates), paper eqs. (1)–(9), SPEC §3:
// conservation laws, the Verlet-list path against an independent O(N²) brute-force sum written
// here from the SPEC's formulas, and fields of known divergence and curl.
#include <gtest/gtest.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <random>
#include <span>
#include <vector>

#include "neighbors/verlet_list.hpp"
#include "particles/particle_state.hpp"
#include "sph/deviatoric_stress.hpp"
#include "sph/sph_model.hpp"
#include "sph/sph_params.hpp"
#include "sph/sph_rates.hpp"

namespace particles = tribosph::particles;
namespace sph = tribosph::sph;
namespace neighbors = tribosph::neighbors;

// Physical scales of the paper's N_l = 3000 model (SPEC §1): a_CG, M_CG, ρ0, μ.
static constexpr double kA = 3000 * 2.85e-10;  // 0.855 µm
static constexpr double kMass = 2.0 * 3000.0 * 3000.0 * 3000.0 * 55.845e-3 / 6.02214076e23;  // kg
static constexpr double kRho0 = 7860.0;
static constexpr double kMu = 52.5e9;

/// A hand-built particle system with everything compute_sph_rates needs.
struct System {
    particles::ParticleState s;
    particles::ParticleTags t;
    particles::DerivedFields d;
    particles::Rates r;
    sph::SphModel m;
    neighbors::VerletList list;
    double skin_over_h = 0.1;  ///< Verlet skin of the list, in units of h_max

    std::size_t size() const { return s.size(); }

    /// Appends an nx×ny×nz simple-cubic block of spacing kA starting at `origin`, positions
    /// perturbed uniformly by ±`jitter` kA per axis, unit-mass-scale kMass (± mass_jitter).
    void add_block(int nx, int ny, int nz, std::array<double, 3> origin, particles::Body body,
                   double jitter, double mass_jitter, std::mt19937_64& rng) {
        std::uniform_real_distribution<double> U(-1.0, 1.0);
        const std::size_t n0 = size(), n = n0 + static_cast<std::size_t>(nx * ny * nz);
        auto grow = [n](auto& v) { v.resize(n, {}); };
        for (auto* f : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.rho, &s.u, &s.sxx, &s.syy, &s.szz,
                        &s.sxy, &s.sxz, &s.syz})
            grow(*f);
        grow(t.mass), grow(t.x0), grow(t.y0), grow(t.z0), grow(t.body), grow(t.layer),
            grow(t.fixed);
        std::size_t idx = n0;
        for (int k = 0; k < nz; ++k)
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i, ++idx) {
                    s.x[idx] = origin[0] + (i + jitter * U(rng)) * kA;
                    s.y[idx] = origin[1] + (j + jitter * U(rng)) * kA;
                    s.z[idx] = origin[2] + (k + jitter * U(rng)) * kA;
                    s.rho[idx] = kRho0;
                    t.mass[idx] = kMass * (1.0 + mass_jitter * U(rng));
                    t.body[idx] = body;
                    t.layer[idx] = k;
                    t.fixed[idx] = 0;
                }
        t.x0 = s.x, t.y0 = s.y, t.z0 = s.z;
    }

    /// update_derived_fields + VerletList::build + compute_sph_rates, as the Simulation does.
    void evaluate() {
        const std::size_t n = size();
        d.resize(n);
        r.resize(n);
        t.own_all();
        sph::update_derived_fields(m, s, t, d);
        const double h_max = *std::max_element(d.h.begin(), d.h.end());
        list.build(s, t, m.kappa * h_max, skin_over_h * h_max, m.cross_body);
        sph::compute_sph_rates(m, s, t, d, list, r);
    }
};

static sph::SphModel default_model() {
    return sph::SphModel::from(sph::SphParams{}, kMu * 1e-9, kRho0 * 1e-3);
}

/// Random velocities (±v0 per component), a random symmetric traceless S (±s0), density
/// ρ0(1 ± 2 %) and u = u0 (1 ± 20 %) so that p ≠ 0 and c > 0.
static void randomise_fields(System& sys, double v0, double s0, double u0, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    auto& s = sys.s;
    for (std::size_t i = 0; i < sys.size(); ++i) {
        s.vx[i] = v0 * U(rng), s.vy[i] = v0 * U(rng), s.vz[i] = v0 * U(rng);
        s.rho[i] = kRho0 * (1.0 + 0.02 * U(rng));
        s.u[i] = u0 * (1.0 + 0.2 * U(rng));
        s.sxx[i] = s0 * U(rng), s.syy[i] = s0 * U(rng);
        s.szz[i] = -s.sxx[i] - s.syy[i];
        s.sxy[i] = s0 * U(rng), s.sxz[i] = s0 * U(rng), s.syz[i] = s0 * U(rng);
    }
}

// ---------------------------------------------------------------------------------------------
// Independent brute-force implementation, written from SPEC §3 eqs. (1)–(9) and (4)–(6).

struct BruteRates {
    std::vector<double> drho, du, du_visc, ax, ay, az;
    std::vector<std::array<double, 6>> dS;  // xx yy zz xy xz yz
    std::vector<std::array<double, 9>>
        G;  // velocity gradient estimate G^αβ = Σ V_j (v_j−v_i)^α ∇^β W
};

/// dW/dr of eq. (4), W = (5/2 − q²) e^{−q²} / (π^{3/2} h³).
static double kernel_dwdr(double r, double h) {
    const double q = r / h;
    return -(7.0 - 2.0 * q * q) * q * std::exp(-q * q) /
           (std::pow(std::numbers::pi, 1.5) * std::pow(h, 4));
}

static BruteRates brute_force_rates(const System& sys) {
    const auto& s = sys.s;
    const auto& m = sys.m;
    const std::size_t n = sys.size();
    std::vector<double> h(n), p(n), c(n);
    std::vector<std::array<double, 9>> sigma(n), S(n);
    for (std::size_t i = 0; i < n; ++i) {
        h[i] = m.eta * std::cbrt(sys.t.mass[i] / s.rho[i]);
        const sph::BodyMaterial& b = m.of(sys.t.body[i]);
        p[i] = b.eos == sph::Eos::linear ? b.bulk_modulus * (s.rho[i] / b.rho0 - 1.0)
                                         : (m.h_cr - 1.0) * s.rho[i] * s.u[i];
        c[i] = b.eos == sph::Eos::linear ? std::sqrt(b.bulk_modulus / s.rho[i])
                                         : std::sqrt(std::max(m.h_cr * p[i] / s.rho[i], 0.0));
        S[i] = {s.sxx[i], s.sxy[i], s.sxz[i], s.sxy[i], s.syy[i],
                s.syz[i], s.sxz[i], s.syz[i], s.szz[i]};
        for (int ab = 0; ab < 9; ++ab)
            sigma[i][ab] = S[i][ab] - (ab % 4 == 0 ? p[i] : 0.0);  // eq. (6)
    }
    BruteRates out;
    out.drho.assign(n, 0), out.du.assign(n, 0), out.du_visc.assign(n, 0);
    out.ax.assign(n, 0), out.ay.assign(n, 0), out.az.assign(n, 0);
    out.dS.assign(n, {}), out.G.assign(n, {});
    for (std::size_t i = 0; i < n; ++i) {
        double a[3] = {0, 0, 0};
        std::array<double, 9> G{};
        for (std::size_t j = 0; j < n; ++j) {
            if (j == i || (!m.cross_body && sys.t.body[j] != sys.t.body[i])) continue;
            const double rij[3] = {s.x[i] - s.x[j], s.y[i] - s.y[j], s.z[i] - s.z[j]};
            const double vij[3] = {s.vx[i] - s.vx[j], s.vy[i] - s.vy[j], s.vz[i] - s.vz[j]};
            const double r = std::sqrt(rij[0] * rij[0] + rij[1] * rij[1] + rij[2] * rij[2]);
            const double hij = 0.5 * (h[i] + h[j]);
            double dwdr;
            if (m.smoothing == sph::PairSmoothing::mean_kernel) {
                if (r >= m.kappa * std::max(h[i], h[j])) continue;
                dwdr = (r < m.kappa * h[i] ? 0.5 * kernel_dwdr(r, h[i]) : 0.0) +
                       (r < m.kappa * h[j] ? 0.5 * kernel_dwdr(r, h[j]) : 0.0);
            } else {
                if (r >= m.kappa * hij) continue;
                dwdr = kernel_dwdr(r, hij);
            }
            double gradW[3];
            for (int k = 0; k < 3; ++k) gradW[k] = dwdr * rij[k] / r;
            const double mj = sys.t.mass[j];
            // (5) artificial viscosity
            const double vr = vij[0] * rij[0] + vij[1] * rij[1] + vij[2] * rij[2];
            double Pi = 0;
            if (vr < 0) {
                const double mu = hij * vr / (r * r + m.av_eps * hij * hij);
                Pi = (-m.av_A * 0.5 * (c[i] + c[j]) * mu + m.av_B * mu * mu) /
                     (0.5 * (s.rho[i] + s.rho[j]));
            }
            Pi *= m.viscosity_sign;  // −Π in the bracket (standard) or +Π (as printed)
            // (1) continuity: dρ_i/dt = Σ m_j (v_i − v_j)·∇_i W_ij  (sign −1: as printed)
            for (int k = 0; k < 3; ++k) out.drho[i] += m.continuity_sign * mj * vij[k] * gradW[k];
            for (int al = 0; al < 3; ++al)
                for (int be = 0; be < 3; ++be) {
                    const double bracket = sigma[i][3 * al + be] / (s.rho[i] * s.rho[i]) +
                                           sigma[j][3 * al + be] / (s.rho[j] * s.rho[j]) -
                                           (al == be ? Pi : 0.0);
                    a[al] += mj * bracket * gradW[be];                         // (2)
                    out.du[i] += 0.5 * mj * bracket * (-vij[al]) * gradW[be];  // (3)
                    // (8)-(9): G^αβ = Σ (m_j/ρ_j)(v_j^α − v_i^α) ∇_i^β W_ij
                    G[3 * al + be] += mj / s.rho[j] * (-vij[al]) * gradW[be];
                }
            double vdotg = 0;
            for (int k = 0; k < 3; ++k) vdotg += vij[k] * gradW[k];
            out.du_visc[i] += 0.5 * mj * Pi * vdotg;  // the −Π δ part of (3)
        }
        out.ax[i] = a[0], out.ay[i] = a[1], out.az[i] = a[2];
        out.G[i] = G;
        // (7) with ε̇ (8) and R (9)
        double e[3][3], R[3][3];
        for (int al = 0; al < 3; ++al)
            for (int be = 0; be < 3; ++be) {
                e[al][be] = 0.5 * (G[3 * al + be] + G[3 * be + al]);
                R[al][be] = 0.5 * (G[3 * al + be] - G[3 * be + al]);
            }
        const double tr = e[0][0] + e[1][1] + e[2][2];
        auto dS = [&](int al, int be) {
            double v =
                2.0 * m.of(sys.t.body[i]).shear_modulus * (e[al][be] - (al == be ? tr / 3.0 : 0.0));
            for (int g = 0; g < 3; ++g)
                v += S[i][3 * al + g] * R[be][g] + S[i][3 * g + be] * R[al][g];
            return v;
        };
        out.dS[i] = {dS(0, 0), dS(1, 1), dS(2, 2), dS(0, 1), dS(0, 2), dS(1, 2)};
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
// Helpers for comparisons.

static double max_abs(std::span<const double> v) {
    double m = 0;
    for (const double x : v) m = std::max(m, std::abs(x));
    return m;
}

static double max_abs_diff(std::span<const double> a, std::span<const double> b) {
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
    return m;
}

static std::array<const particles::Field*, 6> dS_fields(const particles::Rates& r) {
    return {&r.dsxx, &r.dsyy, &r.dszz, &r.dsxy, &r.dsxz, &r.dsyz};
}

/// The largest difference of field `f` of x and y over the largest |value| of y's.
static double field_difference(const particles::Field& x, const particles::Field& y) {
    return max_abs_diff(x, y) / max_abs(y);
}

/// The largest field_difference of the rates of the continuity, momentum, energy and stress
/// equations.
static double worst_relative_difference(const particles::Rates& x, const particles::Rates& y) {
    double worst = 0;
    for (auto f : {&particles::Rates::drho, &particles::Rates::ax, &particles::Rates::ay,
                   &particles::Rates::az, &particles::Rates::du, &particles::Rates::du_visc,
                   &particles::Rates::dsxx, &particles::Rates::dsyy, &particles::Rates::dszz,
                   &particles::Rates::dsxy, &particles::Rates::dsxz, &particles::Rates::dsyz})
        worst = std::max(worst, field_difference(x.*f, y.*f));
    return worst;
}

/// Largest relative difference (field-wise, max-norm) between the list path and brute force.
static double compare_with_brute_force(const System& sys, const BruteRates& b) {
    const auto& r = sys.r;
    double worst = 0;
    auto rel = [&](std::span<const double> got, std::span<const double> want, double scale) {
        const double e = max_abs_diff(got, want) / scale;
        worst = std::max(worst, e);
        return e;
    };
    EXPECT_LT(rel(r.drho, b.drho, max_abs(b.drho)), 1e-12) << "drho";
    EXPECT_LT(rel(r.du, b.du, max_abs(b.du)), 1e-12) << "du";
    EXPECT_LE(max_abs_diff(r.du_visc, b.du_visc),
              1e-12 * std::max(max_abs(b.du_visc), 1e-9 * max_abs(b.du)))
        << "du_visc";
    const double a_scale = std::max({max_abs(b.ax), max_abs(b.ay), max_abs(b.az)});
    EXPECT_LT(rel(r.ax, b.ax, a_scale), 1e-12) << "ax";
    EXPECT_LT(rel(r.ay, b.ay, a_scale), 1e-12) << "ay";
    EXPECT_LT(rel(r.az, b.az, a_scale), 1e-12) << "az";
    double s_scale = 0;
    for (const auto& v : b.dS)
        for (const double x : v) s_scale = std::max(s_scale, std::abs(x));
    const auto got = dS_fields(r);
    for (int k = 0; k < 6; ++k) {
        std::vector<double> want(sys.size());
        for (std::size_t i = 0; i < sys.size(); ++i) want[i] = b.dS[i][k];
        EXPECT_LT(rel(*got[k], want, s_scale), 1e-12) << "dS component " << k;
    }
    return worst;
}

/// Σ m a, Σ m|a|, Σ m(v·a + du) and Σ m(|v·a| + |du|).
struct Budget {
    std::array<double, 3> momentum{};
    double momentum_scale = 0, energy = 0, energy_scale = 0, heating_visc = 0;
};

static Budget budget(const System& sys) {
    Budget b;
    const auto& s = sys.s;
    const auto& r = sys.r;
    for (std::size_t i = 0; i < sys.size(); ++i) {
        const double m = sys.t.mass[i];
        b.momentum[0] += m * r.ax[i], b.momentum[1] += m * r.ay[i], b.momentum[2] += m * r.az[i];
        b.momentum_scale +=
            m * std::sqrt(r.ax[i] * r.ax[i] + r.ay[i] * r.ay[i] + r.az[i] * r.az[i]);
        const double va = s.vx[i] * r.ax[i] + s.vy[i] * r.ay[i] + s.vz[i] * r.az[i];
        b.energy += m * (va + r.du[i]);
        b.energy_scale += m * (std::abs(va) + std::abs(r.du[i]));
        b.heating_visc += m * std::abs(r.du_visc[i]);
    }
    return b;
}

/// A perturbed 8×8×8 block of one body with random fields (masses ±5 %).
static System perturbed_block(std::uint64_t seed, const sph::SphModel& model) {
    std::mt19937_64 rng(seed);
    System sys;
    sys.m = model;
    sys.add_block(8, 8, 8, {0, 0, 0}, particles::Body::substrate, 0.15, 0.05, rng);
    randomise_fields(sys, 20.0, 2e8, 1e5, rng);
    return sys;
}

// ---------------------------------------------------------------------------------------------
// (a) momentum and (b) energy

TEST(SphRates, MomentumIsConservedToRoundOff) {
    for (const bool viscosity : {false, true}) {
        sph::SphModel model = default_model();
        if (!viscosity) model.av_A = model.av_B = 0.0;
        System sys = perturbed_block(11, model);
        sys.evaluate();
        const Budget b = budget(sys);
        const double p = std::hypot(b.momentum[0], b.momentum[1], b.momentum[2]);
        std::printf("[ rates ] viscosity %d: |sum m a| / sum m|a| = %.3e\n", viscosity,
                    p / b.momentum_scale);
        EXPECT_GT(b.momentum_scale, 0.0);
        EXPECT_LT(p, 1e-13 * b.momentum_scale) << "viscosity " << viscosity;
    }
}

TEST(SphRates, SphPartConservesTotalEnergyToRoundOff) {
    for (const auto form : {"standard", "as_printed"}) {
        for (const bool viscosity : {false, true}) {
            sph::SphParams params;
            params.viscosity_form = form;
            sph::SphModel model = sph::SphModel::from(params, kMu * 1e-9, kRho0 * 1e-3);
            if (!viscosity) model.av_A = model.av_B = 0.0;
            System sys = perturbed_block(12, model);
            // Make many pairs approach: superpose a uniform compression on the random field.
            for (std::size_t i = 0; i < sys.size(); ++i) {
                sys.s.vx[i] -= 3e6 * (sys.s.x[i] - 3.5 * kA);
                sys.s.vy[i] -= 3e6 * (sys.s.y[i] - 3.5 * kA);
            }
            sys.evaluate();
            const Budget b = budget(sys);
            std::printf(
                "[ rates ] %s viscosity %d: |sum m (v.a + du)| / scale = %.3e, "
                "sum m|du_visc| / scale = %.3e\n",
                form, viscosity, std::abs(b.energy) / b.energy_scale,
                b.heating_visc / b.energy_scale);
            EXPECT_LT(std::abs(b.energy), 1e-13 * b.energy_scale)
                << form << " viscosity " << viscosity;
            if (viscosity)
                EXPECT_GT(b.heating_visc, 1e-3 * b.energy_scale)
                    << "artificial viscosity not active";
            else
                EXPECT_EQ(b.heating_visc, 0.0);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// (c) the Verlet-list path equals the O(N²) brute-force sum

TEST(SphRates, VerletListPathEqualsBruteForceOnPerturbedLattice) {
    struct Variant {
        const char* name;
        sph::SphParams params;
    };
    std::vector<Variant> variants(4);
    variants[0].name = "standard";
    variants[1].name = "mean_kernel";
    variants[1].params.pair_smoothing = "mean_kernel";
    variants[2].name = "as_printed";
    variants[2].params.continuity_form = "as_printed";
    variants[2].params.viscosity_form = "as_printed";
    variants[3].name = "linear_eos";
    variants[3].params.eos = "linear";
    for (const auto& v : variants) {
        System sys = perturbed_block(21, sph::SphModel::from(v.params, kMu * 1e-9, kRho0 * 1e-3));
        sys.evaluate();
        const BruteRates b = brute_force_rates(sys);
        const double worst = compare_with_brute_force(sys, b);
        std::printf("[ rates ] %s: list vs brute force, worst relative difference %.3e\n", v.name,
                    worst);
        EXPECT_GT(max_abs(b.du_visc), 0.0) << v.name;
        EXPECT_GT(sys.list.packed_entries(), 0u) << v.name;  // the packed vectors are checked
    }
}

TEST(SphRates, TheStaggeredPassesGiveTheRatesOfTheFullPassAtOneState) {
    // The state pass's dρ and dS, and the accelerations pass's a (its stress and viscous parts
    // summed apart) and du_visc, are those of the full pass at the same state; so is the
    // accelerations pass's du with step_dt = 0 once its own next bracket (then its end bracket's
    // work) stands for the start bracket: ½ (Π's heat − the bracket's work), the full pass's.
    System sys = perturbed_block(31, default_model());
    sys.evaluate();
    ASSERT_GT(sys.list.packed_entries(), 0u);
    // the state pass takes a particle's listed clusters in blocks of 16: some list has more
    std::ptrdiff_t longest = 0;
    for (std::size_t i = 0; i < sys.size(); ++i)
        longest = std::max(longest, sys.list.pairs_end(i) - sys.list.pairs_begin(i));
    ASSERT_GT(longest, 16);
    particles::Rates state = sys.r, accelerations = sys.r;
    sph::RateWorkspace ws;
    sph::compute_sph_rates(sys.m, sys.s, sys.t, sys.d, sys.list, state, sph::RatePass::state, ws,
                           0.0);
    for (int pass = 0; pass < 2; ++pass)
        sph::compute_sph_rates(sys.m, sys.s, sys.t, sys.d, sys.list, accelerations,
                               sph::RatePass::accelerations, ws, 0.0);
    double worst = 0;
    for (auto f : {&particles::Rates::drho, &particles::Rates::dsxx, &particles::Rates::dsyy,
                   &particles::Rates::dszz, &particles::Rates::dsxy, &particles::Rates::dsxz,
                   &particles::Rates::dsyz})
        worst = std::max(worst, field_difference(state.*f, sys.r.*f));
    for (auto f : {&particles::Rates::ax, &particles::Rates::ay, &particles::Rates::az,
                   &particles::Rates::du, &particles::Rates::du_visc})
        worst = std::max(worst, field_difference(accelerations.*f, sys.r.*f));
    std::printf(
        "[ rates ] staggered passes against the full pass: worst relative difference %.3e\n",
        worst);
    EXPECT_LT(worst, 1e-13);
    // the viscous part of a is a part: not zero, and not all of it
    EXPECT_GT(max_abs(sys.d.ax_visc), 0.0);
    EXPECT_GT(field_difference(sys.d.ax_stress, accelerations.ax), 1e-6);
}

TEST(SphRates, VerletListPathEqualsBruteForceForTwoBodies) {
    for (const bool cross_body : {false, true}) {
        std::mt19937_64 rng(31);
        System sys;
        sys.m = default_model();
        sys.m.cross_body = cross_body;
        // Substrate block, and a slider block whose lowest layer is one a_CG above the substrate's
        // top layer, as in the model (well inside the cutoff κ h ≈ 3.6 a).
        sys.add_block(8, 8, 4, {0, 0, 0}, particles::Body::substrate, 0.1, 0.05, rng);
        sys.add_block(6, 6, 4, {1.0 * kA, 1.0 * kA, 4.0 * kA}, particles::Body::slider, 0.1, 0.05,
                      rng);
        randomise_fields(sys, 20.0, 2e8, 1e5, rng);
        sys.evaluate();
        const BruteRates b = brute_force_rates(sys);
        const double worst = compare_with_brute_force(sys, b);
        std::printf("[ rates ] two bodies, cross_body %d: worst relative difference %.3e\n",
                    cross_body, worst);
        // No list entry crosses bodies unless cross_body.
        std::size_t crossing = 0;
        for (std::size_t i = 0; i < sys.size(); ++i) {
            for (auto it = sys.list.pairs_begin(i); it != sys.list.pairs_end(i); ++it)
                crossing += sys.t.body[sys.list.cluster(*it).first] != sys.t.body[i];
            for (auto it = sys.list.others_begin(i); it != sys.list.others_end(i); ++it)
                crossing += sys.t.body[sys.list.cluster(*it).first] != sys.t.body[i];
        }
        if (cross_body)
            EXPECT_GT(crossing, 0u);
        else
            EXPECT_EQ(crossing, 0u);
        const Budget bud = budget(sys);
        EXPECT_LT(std::hypot(bud.momentum[0], bud.momentum[1], bud.momentum[2]),
                  1e-13 * bud.momentum_scale);
        EXPECT_LT(std::abs(bud.energy), 1e-13 * bud.energy_scale);
    }
}

TEST(SphRates, BodiesDoNotFeelEachOtherWithoutCrossBody) {
    // With cross_body = false the substrate's rates are those of the substrate alone.
    std::mt19937_64 rng(41);
    System both;
    both.m = default_model();
    both.add_block(8, 8, 4, {0, 0, 0}, particles::Body::substrate, 0.1, 0.05, rng);
    const std::size_t n_sub = both.size();
    both.add_block(8, 8, 4, {0, 0, 4.0 * kA}, particles::Body::slider, 0.1, 0.05, rng);
    randomise_fields(both, 20.0, 2e8, 1e5, rng);
    both.evaluate();

    System alone;
    alone.m = both.m;
    alone.s = both.s;
    alone.t = both.t;
    alone.s.resize(0);
    for (auto [dst, src] : {std::pair{&alone.s.x, &both.s.x},
                            {&alone.s.y, &both.s.y},
                            {&alone.s.z, &both.s.z},
                            {&alone.s.vx, &both.s.vx},
                            {&alone.s.vy, &both.s.vy},
                            {&alone.s.vz, &both.s.vz},
                            {&alone.s.rho, &both.s.rho},
                            {&alone.s.u, &both.s.u},
                            {&alone.s.sxx, &both.s.sxx},
                            {&alone.s.syy, &both.s.syy},
                            {&alone.s.szz, &both.s.szz},
                            {&alone.s.sxy, &both.s.sxy},
                            {&alone.s.sxz, &both.s.sxz},
                            {&alone.s.syz, &both.s.syz}})
        dst->assign(src->begin(), src->begin() + static_cast<std::ptrdiff_t>(n_sub));
    alone.t.mass.resize(n_sub), alone.t.body.resize(n_sub), alone.t.layer.resize(n_sub);
    alone.t.fixed.resize(n_sub), alone.t.x0.resize(n_sub), alone.t.y0.resize(n_sub),
        alone.t.z0.resize(n_sub);
    alone.evaluate();
    const double a_scale =
        std::max({max_abs(alone.r.ax), max_abs(alone.r.ay), max_abs(alone.r.az)});
    for (std::size_t i = 0; i < n_sub; ++i) {
        EXPECT_NEAR(both.r.ax[i], alone.r.ax[i], 1e-13 * a_scale);
        EXPECT_NEAR(both.r.az[i], alone.r.az[i], 1e-13 * a_scale);
        EXPECT_NEAR(both.r.drho[i], alone.r.drho[i], 1e-13 * max_abs(alone.r.drho));
        EXPECT_NEAR(both.r.dsxz[i], alone.r.dsxz[i], 1e-13 * max_abs(alone.r.dsxz));
    }
}

TEST(SphRates, InvariantUnderReorderingAndThreadCount) {
    System sys = perturbed_block(51, default_model());
    sys.evaluate();
    // Reordering the particles in memory permutes the rates (up to summation order).
    std::vector<std::size_t> perm(sys.size());
    std::iota(perm.begin(), perm.end(), 0);
    std::mt19937_64 rng(52);
    std::shuffle(perm.begin(), perm.end(), rng);
    System shuffled;
    shuffled.m = sys.m;
    shuffled.s = sys.s;
    shuffled.t = sys.t;
    auto apply = [&](particles::Field& dst, const particles::Field& src) {
        for (std::size_t k = 0; k < perm.size(); ++k) dst[k] = src[perm[k]];
    };
    for (auto [dst, src] : {std::pair{&shuffled.s.x, &sys.s.x},
                            {&shuffled.s.y, &sys.s.y},
                            {&shuffled.s.z, &sys.s.z},
                            {&shuffled.s.vx, &sys.s.vx},
                            {&shuffled.s.vy, &sys.s.vy},
                            {&shuffled.s.vz, &sys.s.vz},
                            {&shuffled.s.rho, &sys.s.rho},
                            {&shuffled.s.u, &sys.s.u},
                            {&shuffled.s.sxx, &sys.s.sxx},
                            {&shuffled.s.syy, &sys.s.syy},
                            {&shuffled.s.szz, &sys.s.szz},
                            {&shuffled.s.sxy, &sys.s.sxy},
                            {&shuffled.s.sxz, &sys.s.sxz},
                            {&shuffled.s.syz, &sys.s.syz},
                            {&shuffled.t.mass, &sys.t.mass}})
        apply(*dst, *src);
    shuffled.evaluate();
    const double a_scale = std::max({max_abs(sys.r.ax), max_abs(sys.r.ay), max_abs(sys.r.az)});
    for (std::size_t k = 0; k < perm.size(); ++k) {
        const std::size_t i = perm[k];
        EXPECT_NEAR(shuffled.r.ax[k], sys.r.ax[i], 1e-12 * a_scale);
        EXPECT_NEAR(shuffled.r.ay[k], sys.r.ay[i], 1e-12 * a_scale);
        EXPECT_NEAR(shuffled.r.drho[k], sys.r.drho[i], 1e-12 * max_abs(sys.r.drho));
        EXPECT_NEAR(shuffled.r.du[k], sys.r.du[i], 1e-12 * max_abs(sys.r.du));
        EXPECT_NEAR(shuffled.r.dsxy[k], sys.r.dsxy[i], 1e-12 * max_abs(sys.r.dsxy));
    }
#ifdef _OPENMP
    // Each particle's sum runs in list order, so 1 and 2 threads give bit-identical rates
    // (documented in sph_rates.hpp): exact equality is by construction here.
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    System one = sys;
    one.evaluate();
    omp_set_num_threads(2);
    System two = sys;
    two.evaluate();
    omp_set_num_threads(saved);
    EXPECT_EQ(one.r.ax, two.r.ax);
    EXPECT_EQ(one.r.du, two.r.du);
    EXPECT_EQ(one.r.drho, two.r.drho);
    EXPECT_EQ(one.r.dsyz, two.r.dsyz);
#endif
}

TEST(SphRates, TheSkinChangesTheListAndTheRatesByRoundingOnly) {
    // Pairs beyond the cutoff add exact zeros, and every pair within it is computed once on any
    // list, so a longer list (a larger skin) gives the same sums up to their order: the packed
    // entries (two clusters to a vector, VerletList) depend on which members lie within the
    // list radius, and a particle's own sums take their terms in the order of its entries.
    System tight = perturbed_block(53, default_model());
    System wide = tight;
    tight.skin_over_h = 0.01;
    wide.skin_over_h = 0.5;
    tight.evaluate();
    wide.evaluate();
    EXPECT_GT(wide.list.total_entries(), tight.list.total_entries() * 5 / 4);
    EXPECT_GT(tight.list.packed_entries(), 0u);
    EXPECT_GT(wide.list.packed_entries(), 0u);
    const double worst = worst_relative_difference(tight.r, wide.r);
    std::printf("[ rates ] skin 0.01 h against 0.5 h: worst relative difference %.3e\n", worst);
    EXPECT_LT(worst, 1e-13);
}

// ---------------------------------------------------------------------------------------------
// (d)–(g): fields of known divergence and curl on an exact 12³ lattice of M_CG particles.
// By default the density is the lattice's own, ρ = M_CG/a³ = 8.012 g/cm³, so that m/ρ = a³ and
// h = 1.2 a. Interior particles: lattice index 4..7 on every axis (their κ h = 3.6 a
// neighbourhood is complete).

static constexpr int kN = 12;
static constexpr double kRhoLattice = kMass / (kA * kA * kA);

static System exact_lattice(const sph::SphModel& model, double rho = kRhoLattice) {
    std::mt19937_64 rng(1);
    System sys;
    sys.m = model;
    sys.add_block(kN, kN, kN, {0, 0, 0}, particles::Body::substrate, 0.0, 0.0, rng);
    for (auto& r : sys.s.rho) r = rho;
    return sys;
}

static bool interior(std::size_t idx) {
    const int i = static_cast<int>(idx % kN), j = static_cast<int>(idx / kN % kN),
              k = static_cast<int>(idx / (kN * kN));
    auto in = [](int c) { return c >= 4 && c <= kN - 5; };
    return in(i) && in(j) && in(k);
}

static constexpr double kCentre = 0.5 * (kN - 1) * kA;

/// Lattice first moment c: Σ_j (m/ρ) r_ij^α ∇^β W_ij = −c δ^αβ at an interior particle,
/// computed here directly so that SPH's estimate of a linear field, G = c ∇v, can be checked
/// exactly (c → 1 in the continuum without the cut).
static double lattice_moment(const System& sys) {
    const double vol = sys.t.mass[0] / sys.s.rho[0], h = sys.d.h[0], kappa = sys.m.kappa;
    double sum = 0;
    const int n = 6;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            for (int k = -n; k <= n; ++k) {
                const double r2 = (i * i + j * j + k * k) * kA * kA;
                if (r2 == 0 || r2 >= kappa * kappa * h * h) continue;
                const double rx = -i * kA;
                sum += vol * rx * kernel_dwdr(std::sqrt(r2), h) * rx / std::sqrt(r2);
            }
    return -sum;
}

TEST(SphRates, UniformTranslationGivesNoRates) {
    sph::SphModel model = default_model();
    System sys = exact_lattice(model);
    for (std::size_t i = 0; i < sys.size(); ++i) {
        sys.s.vx[i] = 123.0, sys.s.vy[i] = -45.0, sys.s.vz[i] = 67.0;
        sys.s.u[i] = 1e5;  // uniform pressure p = 0.4 ρ0 u = 3.1e8 Pa, S = 0
    }
    sys.evaluate();
    const double h = sys.d.h[0], v = std::sqrt(123.0 * 123.0 + 45.0 * 45.0 + 67.0 * 67.0);
    const double drho_scale = kRho0 * v / h, du_scale = sys.d.p[0] / kRho0 * v / h;
    const double ds_scale = 2 * kMu * v / h;
    const double a_scale = std::max({max_abs(sys.r.ax), max_abs(sys.r.ay), max_abs(sys.r.az)});
    ASSERT_GT(a_scale, 0.0);  // the free surfaces are pushed out by p
    double a_interior = 0;
    int n_interior = 0;
    for (std::size_t i = 0; i < sys.size(); ++i) {
        EXPECT_LE(std::abs(sys.r.drho[i]), 1e-12 * drho_scale);
        EXPECT_LE(std::abs(sys.r.du[i]), 1e-12 * du_scale);
        EXPECT_LE(std::abs(sys.r.du_visc[i]), 1e-12 * du_scale);
        for (const auto* f : dS_fields(sys.r)) EXPECT_LE(std::abs((*f)[i]), 1e-12 * ds_scale);
        if (!interior(i)) continue;
        ++n_interior;
        a_interior = std::max(
            {a_interior, std::abs(sys.r.ax[i]), std::abs(sys.r.ay[i]), std::abs(sys.r.az[i])});
    }
    std::printf("[ rates ] translation: interior max|a| / max|a| = %.3e over %d particles\n",
                a_interior / a_scale, n_interior);
    EXPECT_EQ(n_interior, 64);
    EXPECT_LT(a_interior, 1e-12 * a_scale);
    // The +x face is pushed outwards (+x) by the pressure, the −x face towards −x.
    const std::size_t mid = static_cast<std::size_t>((kN / 2) * kN * kN + (kN / 2) * kN);
    EXPECT_GT(sys.r.ax[mid + kN - 1], 0.0);
    EXPECT_LT(sys.r.ax[mid], 0.0);
}

/// Ω = [ω]×, v = Ω (x − c): Ω^{xy} = −ω_z, Ω^{yx} = ω_z, etc.
static std::array<double, 9> spin(const std::array<double, 3>& w) {
    return {0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0};
}

static void set_linear_velocity(System& sys, const std::array<double, 9>& A) {
    for (std::size_t i = 0; i < sys.size(); ++i) {
        const double d[3] = {sys.s.x[i] - kCentre, sys.s.y[i] - kCentre, sys.s.z[i] - kCentre};
        sys.s.vx[i] = A[0] * d[0] + A[1] * d[1] + A[2] * d[2];
        sys.s.vy[i] = A[3] * d[0] + A[4] * d[1] + A[5] * d[2];
        sys.s.vz[i] = A[6] * d[0] + A[7] * d[1] + A[8] * d[2];
    }
}

TEST(SphRates, RigidRotationHasNoStrainRateAndRecoversTheSpin) {
    const std::array<double, 3> omega{0.9e6, -1.4e6, 2.2e6};  // rad/s: |v| ≲ 20 m/s at the corners
    const double w = std::hypot(omega[0], omega[1], omega[2]);
    const auto Om = spin(omega);
    System sys = exact_lattice(default_model());
    set_linear_velocity(sys, Om);
    sys.evaluate();
    const double c = lattice_moment(sys);
    std::printf("[ rates ] lattice moment c = %.6f (h/a = %.4f)\n", c, sys.d.h[0] / kA);
    const BruteRates b = brute_force_rates(sys);
    double worst_R = 0, worst_R_exact = 0;
    for (std::size_t i = 0; i < sys.size(); ++i) {
        // (ω × r_ij)·r_ij = 0 for every pair: no density change anywhere, surface included.
        EXPECT_LE(std::abs(sys.r.drho[i]), 1e-10 * kRho0 * w);
        if (!interior(i)) continue;
        for (const auto* f : dS_fields(sys.r)) EXPECT_LE(std::abs((*f)[i]), 1e-10 * 2 * kMu * w);
        const auto R = sph::rotation_rate(b.G[i]);
        for (int ab = 0; ab < 9; ++ab) {
            worst_R = std::max(worst_R, std::abs(R[ab] - Om[ab]) / w);
            worst_R_exact = std::max(worst_R_exact, std::abs(R[ab] - c * Om[ab]) / w);
        }
    }
    std::printf(
        "[ rates ] rotation: interior max|R - Omega| / |omega| = %.4e, |R - c Omega| = %.3e\n",
        worst_R, worst_R_exact);
    // R = c Ω exactly on the lattice. c = 1.0265 at h = 1.2 a: the unnormalised gradient of
    // eq. (9) with the κ = 3 cut (W(3h) < 0) overestimates by 2.65 % (see the kernel test), so
    // "within 1 %" is out of reach for this kernel; the bound is 3 %.
    EXPECT_LT(worst_R_exact, 1e-10);
    EXPECT_NEAR(c, 1.0265, 1e-4);
    EXPECT_LT(worst_R, 0.03);
}

TEST(SphRates, RigidRotationRotatesAUniformStressByTheJaumannTerm) {
    // With a uniform non-zero S, eq. (7) for a rigid rotation is dS = R S − S R with R = c Ω.
    const std::array<double, 3> omega{-1.1e6, 0.7e6, 1.9e6};
    const auto Om = spin(omega);
    System sys = exact_lattice(default_model());
    set_linear_velocity(sys, Om);
    const sph::Sym6 S{2e8, -0.5e8, -1.5e8, 0.8e8, -0.3e8, 1.2e8};
    for (std::size_t i = 0; i < sys.size(); ++i) {
        sys.s.sxx[i] = S[0], sys.s.syy[i] = S[1], sys.s.szz[i] = S[2];
        sys.s.sxy[i] = S[3], sys.s.sxz[i] = S[4], sys.s.syz[i] = S[5];
    }
    sys.evaluate();
    const double c = lattice_moment(sys);
    const double s3[9] = {S[0], S[3], S[4], S[3], S[1], S[5], S[4], S[5], S[2]};
    double expected[9];  // Ω S − S Ω
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            double v = 0;
            for (int g = 0; g < 3; ++g)
                v += Om[3 * a + g] * s3[3 * g + b] - s3[3 * a + g] * Om[3 * g + b];
            expected[3 * a + b] = v;
        }
    const int comp[6] = {0, 4, 8, 1, 2, 5};
    double scale = 0;
    for (const double e : expected) scale = std::max(scale, std::abs(e));
    double worst = 0, worst_exact = 0;
    for (std::size_t i = 0; i < sys.size(); ++i) {
        if (!interior(i)) continue;
        const auto f = dS_fields(sys.r);
        for (int k = 0; k < 6; ++k) {
            worst = std::max(worst, std::abs((*f[k])[i] - expected[comp[k]]) / scale);
            worst_exact =
                std::max(worst_exact, std::abs((*f[k])[i] - c * expected[comp[k]]) / scale);
        }
    }
    std::printf(
        "[ rates ] Jaumann: interior max|dS - (OmS - SOm)| / scale = %.4e, vs c(...) %.3e\n", worst,
        worst_exact);
    EXPECT_LT(worst_exact, 1e-8);
    EXPECT_LT(worst, 0.03);  // c − 1 = 2.65 %, as for R
}

TEST(SphRates, JaumannTermPreservesTheStressNorm) {
    // (f) dS/dt = R S − S R for a pure rotation gradient G = Ω (no strain): S(t) = Q S0 Qᵀ with
    // Q the rotation by |ω| t about ω, so |S| is constant. RK4 over one full turn.
    const std::array<double, 3> omega{0.3, -0.5, 0.8};
    const double w = std::hypot(omega[0], omega[1], omega[2]);
    const auto G = spin(omega);
    const sph::Sym6 S0{1.0, -0.3, -0.7, 0.4, -0.2, 0.6};
    auto norm = [](const sph::Sym6& S) {
        return std::sqrt(S[0] * S[0] + S[1] * S[1] + S[2] * S[2] +
                         2 * (S[3] * S[3] + S[4] * S[4] + S[5] * S[5]));
    };
    auto rate = [&](const sph::Sym6& S) { return sph::deviatoric_stress_rate(G, S, kMu); };
    auto axpy = [](const sph::Sym6& S, const sph::Sym6& k, double t) {
        sph::Sym6 o;
        for (int c = 0; c < 6; ++c) o[c] = S[c] + t * k[c];
        return o;
    };
    const int steps = 2000;
    const double T = 2 * std::numbers::pi / w, dt = T / steps;
    sph::Sym6 S = S0;
    const double n0 = norm(S0);
    double worst_norm = 0, worst_exact = 0, worst_trace = 0;
    for (int n = 1; n <= steps; ++n) {
        const auto k1 = rate(S), k2 = rate(axpy(S, k1, dt / 2)), k3 = rate(axpy(S, k2, dt / 2)),
                   k4 = rate(axpy(S, k3, dt));
        for (int c = 0; c < 6; ++c) S[c] += dt / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
        worst_norm = std::max(worst_norm, std::abs(norm(S) / n0 - 1));
        worst_trace = std::max(worst_trace, std::abs(S[0] + S[1] + S[2]) / n0);
        if (n % 250 == 0) {
            // Rodrigues: Q = I + sinθ K + (1 − cosθ) K², K = [ω̂]×, θ = |ω| t.
            const double th = w * n * dt;
            const auto K = spin({omega[0] / w, omega[1] / w, omega[2] / w});
            double Q[9], K2[9];
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) {
                    K2[3 * a + b] = 0;
                    for (int g = 0; g < 3; ++g) K2[3 * a + b] += K[3 * a + g] * K[3 * g + b];
                }
            for (int ab = 0; ab < 9; ++ab)
                Q[ab] =
                    (ab % 4 == 0 ? 1.0 : 0.0) + std::sin(th) * K[ab] + (1 - std::cos(th)) * K2[ab];
            const double s0[9] = {S0[0], S0[3], S0[4], S0[3], S0[1], S0[5], S0[4], S0[5], S0[2]};
            double E[9];
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) {
                    E[3 * a + b] = 0;
                    for (int g = 0; g < 3; ++g)
                        for (int d = 0; d < 3; ++d)
                            E[3 * a + b] += Q[3 * a + g] * s0[3 * g + d] * Q[3 * b + d];
                }
            const double e6[6] = {E[0], E[4], E[8], E[1], E[2], E[5]};
            for (int c = 0; c < 6; ++c)
                worst_exact = std::max(worst_exact, std::abs(S[c] - e6[c]) / n0);
        }
    }
    std::printf(
        "[ rates ] Jaumann RK4 over one turn: max | |S|/|S0| - 1 | = %.3e, max|S - Q S0 Q^T| = "
        "%.3e\n",
        worst_norm, worst_exact);
    EXPECT_LT(worst_norm, 1e-6);
    EXPECT_LT(worst_exact, 1e-6);
    EXPECT_LT(worst_trace, 1e-12);
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(S[c], S0[c], 1e-6 * n0);  // back after one turn
}

TEST(SphRates, DeviatoricStressRateOfAPureStrainIsHookesLaw) {
    // G symmetric, S = 0: dS = 2μ (ε̇ − ⅓ tr ε̇ δ); hand-computed.
    const sph::Mat9 G{3.0, 1.0, 0.5, 1.0, -1.0, 2.0, 0.5, 2.0, 1.0};  // trace 3
    const auto dS = sph::deviatoric_stress_rate(G, sph::Sym6{}, 10.0);
    const double want[6] = {20.0 * 2.0, 20.0 * -2.0, 20.0 * 0.0,
                            20.0 * 1.0, 20.0 * 0.5,  20.0 * 2.0};
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(dS[c], want[c], 1e-12) << c;
}

TEST(SphRates, LinearVelocityFieldRecoversStrainRateAndDivergence) {
    // (g) v = A (x − c) with A symmetric and trace-free: ε̇ = A, dS = 2μ A, dρ = 0 in the interior.
    const std::array<double, 9> A{1.0e6, 0.3e6,  -0.2e6, 0.3e6, -0.4e6,
                                  0.5e6, -0.2e6, 0.5e6,  -0.6e6};
    double a_norm = 0;
    for (const double x : A) a_norm = std::max(a_norm, std::abs(x));
    System sys = exact_lattice(default_model());
    set_linear_velocity(sys, A);
    sys.evaluate();
    const double c = lattice_moment(sys);
    const int comp[6] = {0, 4, 8, 1, 2, 5};
    double worst = 0, worst_exact = 0;
    for (std::size_t i = 0; i < sys.size(); ++i) {
        if (!interior(i)) continue;
        const auto f = dS_fields(sys.r);
        for (int k = 0; k < 6; ++k) {
            const double strain = (*f[k])[i] / (2 * kMu);
            worst = std::max(worst, std::abs(strain - A[comp[k]]) / a_norm);
            worst_exact = std::max(worst_exact, std::abs(strain - c * A[comp[k]]) / a_norm);
        }
        EXPECT_LE(std::abs(sys.r.drho[i]), 1e-9 * kRho0 * a_norm);
    }
    std::printf("[ rates ] v = A x: interior max|eps - A| / |A| = %.4e, |eps - c A| = %.3e\n",
                worst, worst_exact);
    EXPECT_LT(worst_exact, 1e-9);
    EXPECT_LT(worst, 0.03);  // c − 1 = 2.65 % at h = 1.2 a (κ = 3 cut), not within 2 %

    // Known divergence: v = d (x − c) gives dρ/dt = −ρ ∇·v = −3 d ρ (times c on the lattice).
    const double d = 2e5;
    set_linear_velocity(sys, {d, 0, 0, 0, d, 0, 0, 0, d});
    sys.evaluate();
    double worst_div = 0;
    for (std::size_t i = 0; i < sys.size(); ++i) {
        if (!interior(i)) continue;
        const double want = -3 * d * sys.s.rho[i];
        worst_div = std::max(worst_div, std::abs(sys.r.drho[i] / want - 1));
        EXPECT_NEAR(sys.r.drho[i], c * want, 1e-9 * std::abs(want));
        // an isotropic expansion has no deviatoric strain rate
        for (const auto* fld : dS_fields(sys.r)) EXPECT_LE(std::abs((*fld)[i]), 1e-9 * 2 * kMu * d);
    }
    std::printf("[ rates ] divergence: interior max|drho/(-rho div v) - 1| = %.4e\n", worst_div);
    EXPECT_LT(worst_div, 0.03);
}

TEST(SphRates, ModelDensityBelowLatticeDensityInflatesGradients) {
    // The model starts at ρ0 = 7.86 g/cm³ on a lattice whose own density is M_CG/a³ = 8.012
    // g/cm³ (SPEC §1 [choice]); the SPH volumes m/ρ0 then over-fill space by 1.9 % and, with
    // h = 1.2077 a, every velocity-gradient estimate of eqs. (1), (8), (9) comes out
    // c = 1.0378 times the true one at t = 0 (3.8 %; the elastic wave speed likewise).
    const std::array<double, 9> A{1.0e6, 0.3e6,  -0.2e6, 0.3e6, -0.4e6,
                                  0.5e6, -0.2e6, 0.5e6,  -0.6e6};
    System sys = exact_lattice(default_model(), kRho0);
    set_linear_velocity(sys, A);
    sys.evaluate();
    const double c = lattice_moment(sys);
    std::printf("[ rates ] at rho0 = 7.86 g/cm3: h/a = %.4f, lattice moment c = %.5f\n",
                sys.d.h[0] / kA, c);
    EXPECT_NEAR(sys.d.h[0] / kA, 1.2077, 1e-4);
    EXPECT_NEAR(c, 1.0378, 1e-4);
    for (std::size_t i = 0; i < sys.size(); ++i) {
        if (!interior(i)) continue;
        EXPECT_NEAR(sys.r.dsxy[i] / (2 * kMu), c * A[1], 1e-9 * A[0]);
        EXPECT_NEAR(sys.r.dsyy[i] / (2 * kMu), c * A[4], 1e-9 * A[0]);
    }
}

// ---------------------------------------------------------------------------------------------
// run.precision = "mixed": the pair passes in single precision, offsets from each cluster's
// origin, sums in double (sph::MixedPairs)

/// The rates of every pass at sys's state: the full pass, then the state and accelerations
/// passes of the staggered step (into `staggered`).
static void evaluate_all_passes(System& sys, particles::Rates& staggered) {
    sys.evaluate();
    staggered = sys.r;
    sph::RateWorkspace ws;
    sph::compute_sph_rates(sys.m, sys.s, sys.t, sys.d, sys.list, staggered, sph::RatePass::state,
                           ws, 1e-10);
    sph::compute_sph_rates(sys.m, sys.s, sys.t, sys.d, sys.list, staggered,
                           sph::RatePass::accelerations, ws, 1e-10);
}

/// The worst field_difference of the rates of mixed and double precision at one state.
static double mixed_against_double(System sys) {
    particles::Rates staggered_double, staggered_mixed;
    evaluate_all_passes(sys, staggered_double);
    const particles::Rates full_double = sys.r;
    sys.m.mixed_precision = true;
    evaluate_all_passes(sys, staggered_mixed);
    return std::max(worst_relative_difference(sys.r, full_double),
                    worst_relative_difference(staggered_mixed, staggered_double));
}

TEST(SphRatesMixed, AgreeWithDoubleToSinglePrecisionInEveryPassAndForm) {
    std::vector<std::pair<const char*, sph::SphParams>> variants(4);
    variants[0].first = "standard";
    variants[1].first = "mean_kernel";
    variants[1].second.pair_smoothing = "mean_kernel";
    variants[2].first = "as_printed";
    variants[2].second.continuity_form = variants[2].second.viscosity_form = "as_printed";
    variants[3].first = "linear_eos";
    variants[3].second.eos = "linear";
    for (const auto& [name, params] : variants) {
        System sys = perturbed_block(21, sph::SphModel::from(params, kMu * 1e-9, kRho0 * 1e-3));
        const double worst = mixed_against_double(sys);
        std::printf("[ rates ] %s: mixed against double, worst relative difference %.3e\n", name,
                    worst);
        EXPECT_LT(worst, 2e-6) << name;
        EXPECT_GT(worst, 1e-12) << name << ": the mixed pass did not compute in single precision";
    }
}

TEST(SphRatesMixed, ConserveMomentumToSinglePrecision) {
    System sys = perturbed_block(11, default_model());
    sys.m.mixed_precision = true;
    sys.evaluate();
    const Budget b = budget(sys);
    const double p = std::hypot(b.momentum[0], b.momentum[1], b.momentum[2]);
    std::printf("[ rates ] mixed: |sum m a| / sum m|a| = %.3e\n", p / b.momentum_scale);
    EXPECT_LT(p, 1e-7 * b.momentum_scale);
}

TEST(SphRatesMixed, ResolveSeparationsAndVelocitiesFarAlongAFastTrack) {
    // The block 10 mm (11 700 a_CG) along x and y and sliding at 100 m/s: in float its positions
    // resolve only 1e-9 m (1e-3 a_CG) and its velocities 8e-6 m/s; offsets from each
    // cluster's origin give the rates at the origin to single precision.
    System near = perturbed_block(41, default_model());
    near.m.mixed_precision = true;
    System far = near;
    for (std::size_t i = 0; i < far.size(); ++i) {
        far.s.x[i] += 0.01, far.s.y[i] += 0.01;
        far.s.vx[i] += 100.0;
    }
    near.evaluate();
    far.evaluate();
    const double worst = worst_relative_difference(far.r, near.r);
    std::printf("[ rates ] mixed, 10 mm along at 100 m/s against at the origin: %.3e\n", worst);
    EXPECT_LT(worst, 1e-8);
}

TEST(SphRatesMixed, AgreeWithDoubleAcrossBodiesSlidingAt100Ms) {
    // cross_body: pairs of a slider sliding at 100 m/s over the substrate, whose clusters'
    // origins differ by the sliding velocity
    std::mt19937_64 rng(31);
    System sys;
    sys.m = default_model();
    sys.m.cross_body = true;
    sys.add_block(8, 8, 4, {0, 0, 0}, particles::Body::substrate, 0.1, 0.05, rng);
    sys.add_block(6, 6, 4, {1.0 * kA, 1.0 * kA, 4.0 * kA}, particles::Body::slider, 0.1, 0.05, rng);
    randomise_fields(sys, 20.0, 2e8, 1e5, rng);
    for (std::size_t i = 0; i < sys.size(); ++i)
        if (sys.t.body[i] == particles::Body::slider) sys.s.vx[i] += 100.0;
    const double worst = mixed_against_double(sys);
    std::printf("[ rates ] two bodies at 100 m/s: mixed against double %.3e\n", worst);
    EXPECT_LT(worst, 2e-6);
}
