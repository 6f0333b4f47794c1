#include "sph/sph_rates.hpp"

#include <cmath>

#include "particles/parallel_threshold.hpp"
#include "sph/artificial_viscosity.hpp"
#include "sph/deviatoric_stress.hpp"
#include "sph/equation_of_state.hpp"
#include "sph/kernel.hpp"
#include "sph/simd_dispatch.hpp"

namespace tribosph::sph {
namespace {

/// Raw views of the fields the pair loop reads.
struct PairInputs {
    const double *x, *y, *z, *vx, *vy, *vz, *rho, *mass;
    const double *h, *c, *vol, *txx, *tyy, *tzz, *txy, *txz, *tyz;
};

/// Sums of particle i over its neighbours.
struct ParticleSums {
    double drho = 0, du = 0, du_visc = 0, ax = 0, ay = 0, az = 0;
    Mat9 G{};  ///< Σ_j (m_j/ρ_j)(v_j − v_i)^α ∇_i^β W_ij
};

/// The pair loop of particle i: eqs. (1), (2), (3) with (5), and the velocity gradient of
/// (8)–(9). Branch-free, so that it vectorises; pairs beyond the cutoff contribute exactly 0.
template <bool MeanKernel, bool PeriodicY>
[[gnu::always_inline]] inline ParticleSums sum_pairs(const SphModel& m, const PairInputs& in,
                                                     std::size_t i, const std::uint32_t* nb,
                                                     std::size_t count) {
    const ArtificialViscosity viscosity{m.av_A, m.av_B, m.av_eps};
    const double kappa2 = m.kappa * m.kappa;
    const double ly = m.periodic.length, inv_ly = PeriodicY ? 1.0 / ly : 0.0;
    const double xi = in.x[i], yi = in.y[i], zi = in.z[i];
    const double vxi = in.vx[i], vyi = in.vy[i], vzi = in.vz[i];
    const double hi = in.h[i], rhoi = in.rho[i], ci = in.c[i];
    const double txxi = in.txx[i], tyyi = in.tyy[i], tzzi = in.tzz[i];
    const double txyi = in.txy[i], txzi = in.txz[i], tyzi = in.tyz[i];
    double drho = 0, du = 0, du_visc = 0, ax = 0, ay = 0, az = 0;
    double g0 = 0, g1 = 0, g2 = 0, g3 = 0, g4 = 0, g5 = 0, g6 = 0, g7 = 0, g8 = 0;
#pragma omp simd reduction(+ : drho, du, du_visc, ax, ay, az, g0, g1, g2, g3, g4, g5, g6, g7, g8)
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t j = nb[k];
        const double dx = xi - in.x[j], dz = zi - in.z[j];
        double dy = yi - in.y[j];
        if constexpr (PeriodicY) dy -= ly * std::nearbyint(dy * inv_ly);  // minimum image
        const double r2 = dx * dx + dy * dy + dz * dz;
        const double hj = in.h[j];
        const double hij = 0.5 * (hi + hj);
        // ∇_i W_ij = F r_ij with F = (dW/dr)/r of eq. (4), truncated at r = κ h
        double F;
        if constexpr (MeanKernel) {
            const double Fi = SuperGaussianKernel::derivative_over_r(r2, hi);
            const double Fj = SuperGaussianKernel::derivative_over_r(r2, hj);
            F = 0.5 * ((r2 < kappa2 * hi * hi ? Fi : 0.0) + (r2 < kappa2 * hj * hj ? Fj : 0.0));
        } else {
            const double Fij = SuperGaussianKernel::derivative_over_r(r2, hij);
            F = r2 < kappa2 * hij * hij ? Fij : 0.0;
        }
        const double gx = F * dx, gy = F * dy, gz = F * dz;
        const double dvx = vxi - in.vx[j], dvy = vyi - in.vy[j], dvz = vzi - in.vz[j];
        const double mj = in.mass[j];
        const double dv_dot_g = dvx * gx + dvy * gy + dvz * gz;
        // (1) continuity
        drho += m.continuity_sign * mj * dv_dot_g;
        // (5) artificial viscosity, entering (2)-(3) like a pressure
        const double pi_ij = m.viscosity_sign * viscosity(dvx * dx + dvy * dy + dvz * dz, r2, hij,
                                                          ci, in.c[j], rhoi, in.rho[j]);
        // bracket of (2)-(3): σ_i/ρ_i² + σ_j/ρ_j² − Π δ
        const double txx = txxi + in.txx[j] - pi_ij;
        const double tyy = tyyi + in.tyy[j] - pi_ij;
        const double tzz = tzzi + in.tzz[j] - pi_ij;
        const double txy = txyi + in.txy[j];
        const double txz = txzi + in.txz[j];
        const double tyz = tyzi + in.tyz[j];
        // (2) momentum: a^α += m_j T^αβ ∇^β W
        const double fx = mj * (txx * gx + txy * gy + txz * gz);
        const double fy = mj * (txy * gx + tyy * gy + tyz * gz);
        const double fz = mj * (txz * gx + tyz * gy + tzz * gz);
        ax += fx;
        ay += fy;
        az += fz;
        // (3) energy: du += ½ m_j T^αβ (v_j − v_i)^α ∇^β W, and its viscous part
        du -= 0.5 * (fx * dvx + fy * dvy + fz * dvz);
        du_visc += 0.5 * mj * pi_ij * dv_dot_g;
        // (8)-(9): G^αβ += (m_j/ρ_j)(v_j − v_i)^α ∇^β W
        const double vol = in.vol[j];
        const double wx = -vol * dvx, wy = -vol * dvy, wz = -vol * dvz;
        g0 += wx * gx, g1 += wx * gy, g2 += wx * gz;
        g3 += wy * gx, g4 += wy * gy, g5 += wy * gz;
        g6 += wz * gx, g7 += wz * gy, g8 += wz * gz;
    }
    return {drho, du, du_visc, ax, ay, az, {g0, g1, g2, g3, g4, g5, g6, g7, g8}};
}

TRIBOSPH_TARGET_CLONES ParticleSums sum_pairs_mean_h(const SphModel& m, const PairInputs& in,
                                                     std::size_t i, const std::uint32_t* nb,
                                                     std::size_t count) {
    return sum_pairs<false, false>(m, in, i, nb, count);
}

TRIBOSPH_TARGET_CLONES ParticleSums sum_pairs_mean_kernel(const SphModel& m, const PairInputs& in,
                                                          std::size_t i, const std::uint32_t* nb,
                                                          std::size_t count) {
    return sum_pairs<true, false>(m, in, i, nb, count);
}

TRIBOSPH_TARGET_CLONES ParticleSums sum_pairs_mean_h_periodic(const SphModel& m,
                                                              const PairInputs& in, std::size_t i,
                                                              const std::uint32_t* nb,
                                                              std::size_t count) {
    return sum_pairs<false, true>(m, in, i, nb, count);
}

TRIBOSPH_TARGET_CLONES ParticleSums sum_pairs_mean_kernel_periodic(const SphModel& m,
                                                                   const PairInputs& in,
                                                                   std::size_t i,
                                                                   const std::uint32_t* nb,
                                                                   std::size_t count) {
    return sum_pairs<true, true>(m, in, i, nb, count);
}

/// The pair loop matching the model's options.
using PairSum = ParticleSums (*)(const SphModel&, const PairInputs&, std::size_t,
                                 const std::uint32_t*, std::size_t);
PairSum select_pair_sum(const SphModel& m) {
    const bool mean_kernel = m.smoothing == PairSmoothing::mean_kernel;
    if (m.periodic.enabled())
        return mean_kernel ? sum_pairs_mean_kernel_periodic : sum_pairs_mean_h_periodic;
    return mean_kernel ? sum_pairs_mean_kernel : sum_pairs_mean_h;
}

}  // namespace

void update_derived_fields(const SphModel& m, const particles::ParticleState& s,
                           const particles::ParticleTags& tags, particles::DerivedFields& d) {
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        d.h[i] = smoothing_length(m, tags.mass[i], s.rho[i]);
        const auto [p, c] = equation_of_state(m, s.rho[i], s.u[i]);
        d.p[i] = p;
        d.c[i] = c;
        d.vol[i] = tags.mass[i] / s.rho[i];
        const double inv_rho2 = 1.0 / (s.rho[i] * s.rho[i]);
        d.txx[i] = (s.sxx[i] - p) * inv_rho2;
        d.tyy[i] = (s.syy[i] - p) * inv_rho2;
        d.tzz[i] = (s.szz[i] - p) * inv_rho2;
        d.txy[i] = s.sxy[i] * inv_rho2;
        d.txz[i] = s.sxz[i] * inv_rho2;
        d.tyz[i] = s.syz[i] * inv_rho2;
    }
}

void compute_sph_rates(const SphModel& m, const particles::ParticleState& s,
                       const particles::ParticleTags& tags, const particles::DerivedFields& d,
                       const neighbors::VerletList& list, particles::Rates& r) {
    const std::size_t n = s.size();
    const PairInputs in{s.x.data(),   s.y.data(),   s.z.data(),       s.vx.data(),  s.vy.data(),
                        s.vz.data(),  s.rho.data(), tags.mass.data(), d.h.data(),   d.c.data(),
                        d.vol.data(), d.txx.data(), d.tyy.data(),     d.tzz.data(), d.txy.data(),
                        d.txz.data(), d.tyz.data()};
    const PairSum sum_pairs_of = select_pair_sum(m);

#pragma omp parallel for schedule(dynamic, 64) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t* nb = list.begin(i);
        const auto count = static_cast<std::size_t>(list.end(i) - nb);
        const ParticleSums sums = sum_pairs_of(m, in, i, nb, count);
        r.drho[i] = sums.drho;
        r.du[i] = sums.du;
        r.du_visc[i] = sums.du_visc;
        r.ax[i] = sums.ax;
        r.ay[i] = sums.ay;
        r.az[i] = sums.az;
        // (7) Jaumann-rotated Hooke's law
        const Sym6 S{s.sxx[i], s.syy[i], s.szz[i], s.sxy[i], s.sxz[i], s.syz[i]};
        const Sym6 dS = deviatoric_stress_rate(sums.G, S, m.shear_modulus);
        r.dsxx[i] = dS[0];
        r.dsyy[i] = dS[1];
        r.dszz[i] = dS[2];
        r.dsxy[i] = dS[3];
        r.dsxz[i] = dS[4];
        r.dsyz[i] = dS[5];
    }
}

}  // namespace tribosph::sph
