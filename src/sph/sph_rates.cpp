#include "sph/sph_rates.hpp"

#include "sph/artificial_viscosity.hpp"
#include "sph/deviatoric_stress.hpp"
#include "sph/equation_of_state.hpp"
#include "sph/kernel.hpp"

namespace tribosph::sph {

void update_derived_fields(const SphModel& m, const particles::ParticleState& s,
                           const particles::ParticleTags& tags, particles::DerivedFields& d) {
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        d.h[i] = smoothing_length(m, tags.mass[i], s.rho[i]);
        const auto [p, c] = equation_of_state(m, s.rho[i], s.u[i]);
        d.p[i] = p;
        d.c[i] = c;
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
    const ArtificialViscosity viscosity{m.av_A, m.av_B, m.av_eps};
    const double kappa2 = m.kappa * m.kappa;
    const bool mean_kernel = m.smoothing == PairSmoothing::mean_kernel;

#pragma omp parallel for schedule(dynamic, 128)
    for (std::size_t i = 0; i < n; ++i) {
        const double xi = s.x[i], yi = s.y[i], zi = s.z[i];
        const double vxi = s.vx[i], vyi = s.vy[i], vzi = s.vz[i];
        const double hi = d.h[i], rhoi = s.rho[i], ci = d.c[i];
        double drho = 0, du = 0, du_visc = 0, ax = 0, ay = 0, az = 0;
        Mat9 G{};
        for (const std::uint32_t* it = list.begin(i); it != list.end(i); ++it) {
            const std::uint32_t j = *it;
            const double dx = xi - s.x[j], dy = yi - s.y[j], dz = zi - s.z[j];
            const double r2 = dx * dx + dy * dy + dz * dz;
            const double hj = d.h[j];
            const double hij = 0.5 * (hi + hj);
            // ∇_i W_ij = F r_ij with F = (dW/dr)/r, eq. (4), truncated at κ h
            double F;
            if (mean_kernel) {
                const double hmax = hi > hj ? hi : hj;
                if (r2 >= kappa2 * hmax * hmax) continue;
                F = 0.0;
                if (r2 < kappa2 * hi * hi) F += 0.5 * SuperGaussianKernel::derivative_over_r(r2, hi);
                if (r2 < kappa2 * hj * hj) F += 0.5 * SuperGaussianKernel::derivative_over_r(r2, hj);
            } else {
                if (r2 >= kappa2 * hij * hij) continue;
                F = SuperGaussianKernel::derivative_over_r(r2, hij);
            }
            const double gx = F * dx, gy = F * dy, gz = F * dz;
            const double dvx = vxi - s.vx[j], dvy = vyi - s.vy[j], dvz = vzi - s.vz[j];
            const double mj = tags.mass[j];
            const double dv_dot_g = dvx * gx + dvy * gy + dvz * gz;
            // (1) continuity
            drho += m.continuity_sign * mj * dv_dot_g;
            // (5) artificial viscosity, entering (2)-(3) like a pressure
            const double pi_ij =
                m.viscosity_sign *
                viscosity(dvx * dx + dvy * dy + dvz * dz, r2, hij, ci, d.c[j], rhoi, s.rho[j]);
            // bracket of (2)-(3): σ_i/ρ_i² + σ_j/ρ_j² − Π δ
            const double txx = d.txx[i] + d.txx[j] - pi_ij;
            const double tyy = d.tyy[i] + d.tyy[j] - pi_ij;
            const double tzz = d.tzz[i] + d.tzz[j] - pi_ij;
            const double txy = d.txy[i] + d.txy[j];
            const double txz = d.txz[i] + d.txz[j];
            const double tyz = d.tyz[i] + d.tyz[j];
            // (2) momentum: a^α += m_j T^αβ ∇^β W
            const double fx = mj * (txx * gx + txy * gy + txz * gz);
            const double fy = mj * (txy * gx + tyy * gy + tyz * gz);
            const double fz = mj * (txz * gx + tyz * gy + tzz * gz);
            ax += fx;
            ay += fy;
            az += fz;
            // (3) energy: du += ½ m_j T^αβ (v_j − v_i)^α ∇^β W
            du -= 0.5 * (fx * dvx + fy * dvy + fz * dvz);
            du_visc += 0.5 * mj * pi_ij * dv_dot_g;
            // (8)-(9): G^αβ += (m_j/ρ_j)(v_j − v_i)^α ∇^β W
            const double vol = mj / s.rho[j];
            const double wx = -vol * dvx, wy = -vol * dvy, wz = -vol * dvz;
            G[0] += wx * gx, G[1] += wx * gy, G[2] += wx * gz;
            G[3] += wy * gx, G[4] += wy * gy, G[5] += wy * gz;
            G[6] += wz * gx, G[7] += wz * gy, G[8] += wz * gz;
        }
        r.drho[i] = drho;
        r.du[i] = du;
        r.du_visc[i] = du_visc;
        r.ax[i] = ax;
        r.ay[i] = ay;
        r.az[i] = az;
        // (7) Jaumann-rotated Hooke's law
        const Sym6 S{s.sxx[i], s.syy[i], s.szz[i], s.sxy[i], s.sxz[i], s.syz[i]};
        const Sym6 dS = deviatoric_stress_rate(G, S, m.shear_modulus);
        r.dsxx[i] = dS[0];
        r.dsyy[i] = dS[1];
        r.dszz[i] = dS[2];
        r.dsxy[i] = dS[3];
        r.dsxz[i] = dS[4];
        r.dsyz[i] = dS[5];
    }
}

}  // namespace tribosph::sph
