#include "sph/sph_rates.hpp"

#include <cmath>

#include "particles/parallel_threshold.hpp"
#include "sph/artificial_viscosity.hpp"
#include "sph/deviatoric_stress.hpp"
#include "sph/equation_of_state.hpp"
#include "sph/kernel.hpp"
#include "sph/lanes.hpp"
#include "sph/simd_dispatch.hpp"

namespace tribosph::sph {
namespace {

/// Raw views of the fields the pair loop reads; m* (the step-mean σ/ρ²) only in the
/// accelerations pass.
struct PairInputs {
    const double *x, *y, *z, *vx, *vy, *vz, *rho, *mass;
    const double *h, *c, *vol, *txx, *tyy, *tzz, *txy, *txz, *tyz;
    const double *mxx, *myy, *mzz, *mxy, *mxz, *myz;
};

/// The particles of one cluster, one per lane; lanes beyond the cluster's size repeat its first
/// particle (finite values whose results are dropped). What a pass does not read stays unset.
struct ClusterLanes {
    Lanes x, y, z, vx, vy, vz, h, rho, c, txx, tyy, tzz, txy, txz, tyz;
    Lanes mxx, myy, mzz, mxy, mxz, myz;
};

template <RatePass Pass>
[[gnu::always_inline]] inline ClusterLanes load_cluster(const PairInputs& in,
                                                        const neighbors::Cluster& cl) {
    ClusterLanes L;
    for (std::size_t l = 0; l < lane_count; ++l) {
        const std::size_t i = cl.first + (l < cl.count ? l : 0);
        L.x[l] = in.x[i], L.y[l] = in.y[i], L.z[l] = in.z[i];
        L.vx[l] = in.vx[i], L.vy[l] = in.vy[i], L.vz[l] = in.vz[i];
        L.h[l] = in.h[i];
        if constexpr (Pass == RatePass::state) continue;
        L.rho[l] = in.rho[i], L.c[l] = in.c[i];
        L.txx[l] = in.txx[i], L.tyy[l] = in.tyy[i], L.tzz[l] = in.tzz[i];
        L.txy[l] = in.txy[i], L.txz[l] = in.txz[i], L.tyz[l] = in.tyz[i];
        if constexpr (Pass != RatePass::accelerations) continue;
        L.mxx[l] = in.mxx[i], L.myy[l] = in.myy[i], L.mzz[l] = in.mzz[i];
        L.mxy[l] = in.mxy[i], L.mxz[l] = in.mxz[i], L.myz[l] = in.myz[i];
    }
    return L;
}

/// T·r_ij for the symmetric bracket T = (xx, yy, zz, xy, xz, yz).
struct TimesR {
    Lanes x, y, z;
};
[[gnu::always_inline]] inline TimesR times_r(Lanes txx, Lanes tyy, Lanes tzz, Lanes txy, Lanes txz,
                                             Lanes tyz, Lanes dx, Lanes dy, Lanes dz) {
    return {txx * dx + txy * dy + txz * dz, txy * dx + tyy * dy + tyz * dz,
            txz * dx + tyz * dy + tzz * dz};
}

/// The pair loop of one cluster against its list, each member in its own lane, summed over the
/// list in its order; pairs beyond the cutoff (and a member with itself) contribute exact zeros.
/// By `Pass` (RatePass):
/// - all: (1), (2), (3) with (5), and the velocity gradient of (8)–(9), then (7) per member;
/// - state: (1) and the velocity gradient, then (7) — no stress, no viscosity;
/// - accelerations: (2) with (5) at the present σ/ρ², and (3) with the step-mean bracket m
///   (σ/ρ² averaged over the step's start and now) and the same Π.
template <RatePass Pass, bool MeanKernel, bool PeriodicY>
[[gnu::always_inline]] inline void cluster_rates(const SphModel& m, const PairInputs& in,
                                                 const particles::ParticleState& s,
                                                 const neighbors::Cluster& cl,
                                                 const std::uint32_t* nb, std::size_t count,
                                                 particles::Rates& r) {
    constexpr bool state_rates = Pass != RatePass::accelerations;
    constexpr bool stresses = Pass != RatePass::state;
    const ArtificialViscosity viscosity{m.av_A, m.av_B, m.av_eps};
    const double kappa2 = m.kappa * m.kappa;
    const double ly = m.periodic.length, inv_ly = PeriodicY ? 1.0 / ly : 0.0;
    const Lanes zero{};
    const ClusterLanes I = load_cluster<Pass>(in, cl);
    Lanes drho{}, twice_du{}, twice_du_visc{}, ax{}, ay{}, az{};
    Lanes g0{}, g1{}, g2{}, g3{}, g4{}, g5{}, g6{}, g7{}, g8{};
    for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t j = nb[k];
        const Lanes dx = I.x - in.x[j], dz = I.z - in.z[j];
        Lanes dy = I.y - in.y[j];
        if constexpr (PeriodicY) dy -= ly * nearest_integer(dy * inv_ly);  // minimum image
        const Lanes r2 = dx * dx + dy * dy + dz * dz;
        const double hj = in.h[j];
        const Lanes hij = 0.5 * (I.h + hj);
        // ∇_i W_ij = F r_ij with F = (dW/dr)/r of eq. (4), truncated at r = κ h
        Lanes F;
        if constexpr (MeanKernel) {
            const Lanes Fi = SuperGaussianKernel::derivative_over_r(r2, I.h);
            const Lanes Fj = SuperGaussianKernel::derivative_over_r(r2, splat<Lanes>(hj));
            F = 0.5 *
                (where(r2 < kappa2 * I.h * I.h, Fi, zero) + where(r2 < kappa2 * hj * hj, Fj, zero));
        } else {
            const Lanes Fij = SuperGaussianKernel::derivative_over_r(r2, hij);
            F = where(r2 < kappa2 * hij * hij, Fij, zero);
        }
        const Lanes dvx = I.vx - in.vx[j], dvy = I.vy - in.vy[j], dvz = I.vz - in.vz[j];
        // What does not need the kernel is formed from r_ij, so that little waits for the exp:
        // v_ij·∇W = F (v_ij·r_ij), T·∇W = F (T·r_ij).
        const Lanes vr = dvx * dx + dvy * dy + dvz * dz;
        const Lanes mF = in.mass[j] * F;
        if constexpr (stresses) {
            // (5) artificial viscosity, entering (2)-(3) like a pressure
            const Lanes pi_ij =
                m.viscosity_sign *
                viscosity(vr, r2, hij, I.c, splat<Lanes>(in.c[j]), I.rho, splat<Lanes>(in.rho[j]));
            // bracket of (2)-(3): σ_i/ρ_i² + σ_j/ρ_j² − Π δ, applied to r_ij
            const TimesR t = times_r(I.txx + in.txx[j] - pi_ij, I.tyy + in.tyy[j] - pi_ij,
                                     I.tzz + in.tzz[j] - pi_ij, I.txy + in.txy[j],
                                     I.txz + in.txz[j], I.tyz + in.tyz[j], dx, dy, dz);
            // (2) momentum: a^α += m_j T^αβ ∇^β W
            ax += mF * t.x;
            ay += mF * t.y;
            az += mF * t.z;
            // (3) energy: du += ½ m_j T^αβ (v_j − v_i)^α ∇^β W, and its viscous part
            // ½ m_j Π v_ij·∇W (the ½ applied after the loop); the staggered scheme's bracket is
            // the step mean, so that the energy gained matches the work of both half-kicks
            if constexpr (Pass == RatePass::accelerations) {
                const TimesR u = times_r(I.mxx + in.mxx[j] - pi_ij, I.myy + in.myy[j] - pi_ij,
                                         I.mzz + in.mzz[j] - pi_ij, I.mxy + in.mxy[j],
                                         I.mxz + in.mxz[j], I.myz + in.myz[j], dx, dy, dz);
                twice_du -= mF * (u.x * dvx + u.y * dvy + u.z * dvz);
            } else {
                twice_du -= mF * (t.x * dvx + t.y * dvy + t.z * dvz);
            }
            twice_du_visc += mF * (pi_ij * vr);
        }
        if constexpr (state_rates) {
            // (1) continuity: dρ/dt += m_j v_ij·∇W
            drho += m.continuity_sign * (mF * vr);
            // (8)-(9): G^αβ += (m_j/ρ_j)(v_j − v_i)^α ∇^β W
            const double vol = in.vol[j];
            const Lanes gx = F * dx, gy = F * dy, gz = F * dz;
            const Lanes wx = -vol * dvx, wy = -vol * dvy, wz = -vol * dvz;
            g0 += wx * gx, g1 += wx * gy, g2 += wx * gz;
            g3 += wy * gx, g4 += wy * gy, g5 += wy * gz;
            g6 += wz * gx, g7 += wz * gy, g8 += wz * gz;
        }
    }
    for (std::uint32_t l = 0; l < cl.count; ++l) {
        const std::size_t i = cl.first + l;
        if constexpr (stresses) {
            r.du[i] = 0.5 * twice_du[l];
            r.du_visc[i] = 0.5 * twice_du_visc[l];
            r.ax[i] = ax[l];
            r.ay[i] = ay[l];
            r.az[i] = az[l];
        }
        if constexpr (!state_rates) continue;
        r.drho[i] = drho[l];
        // (7) Jaumann-rotated Hooke's law
        const Mat9 G{g0[l], g1[l], g2[l], g3[l], g4[l], g5[l], g6[l], g7[l], g8[l]};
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

/// One cluster's rates, compiled for each instruction set, per pass and model option.
using ClusterRates = void (*)(const SphModel&, const PairInputs&, const particles::ParticleState&,
                              const neighbors::Cluster&, const std::uint32_t*, std::size_t,
                              particles::Rates&);

template <RatePass Pass, bool MeanKernel, bool PeriodicY>
TRIBOSPH_TARGET_CLONES void cluster_rates_of(const SphModel& m, const PairInputs& in,
                                             const particles::ParticleState& s,
                                             const neighbors::Cluster& cl, const std::uint32_t* nb,
                                             std::size_t count, particles::Rates& r) {
    cluster_rates<Pass, MeanKernel, PeriodicY>(m, in, s, cl, nb, count, r);
}

template <RatePass Pass>
ClusterRates select_for_pass(const SphModel& m) {
    const bool mean_kernel = m.smoothing == PairSmoothing::mean_kernel;
    if (m.periodic.enabled())
        return mean_kernel ? cluster_rates_of<Pass, true, true>
                           : cluster_rates_of<Pass, false, true>;
    return mean_kernel ? cluster_rates_of<Pass, true, false> : cluster_rates_of<Pass, false, false>;
}

/// The cluster rates matching the pass and the model's options.
ClusterRates select_cluster_rates(const SphModel& m, RatePass pass) {
    switch (pass) {
        case RatePass::state:
            return select_for_pass<RatePass::state>(m);
        case RatePass::accelerations:
            return select_for_pass<RatePass::accelerations>(m);
        default:
            return select_for_pass<RatePass::all>(m);
    }
}

/// Zeroes what `pass` writes of particle i.
void clear_rates(particles::Rates& r, std::size_t i, RatePass pass) {
    if (pass != RatePass::state) r.du[i] = r.du_visc[i] = r.ax[i] = r.ay[i] = r.az[i] = 0.0;
    if (pass == RatePass::accelerations) return;
    r.drho[i] = 0.0;
    r.dsxx[i] = r.dsyy[i] = r.dszz[i] = r.dsxy[i] = r.dsxz[i] = r.dsyz[i] = 0.0;
}

}  // namespace

void update_derived_fields(const SphModel& m, const particles::ParticleState& s,
                           const particles::ParticleTags& tags, particles::DerivedFields& d,
                           bool step_mean) {
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        if (step_mean) {  // the bracket the fields held so far is the step's start
            d.mxx[i] = d.txx[i], d.myy[i] = d.tyy[i], d.mzz[i] = d.tzz[i];
            d.mxy[i] = d.txy[i], d.mxz[i] = d.txz[i], d.myz[i] = d.tyz[i];
        }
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
        if (!step_mean) continue;
        d.mxx[i] = 0.5 * (d.mxx[i] + d.txx[i]), d.myy[i] = 0.5 * (d.myy[i] + d.tyy[i]);
        d.mzz[i] = 0.5 * (d.mzz[i] + d.tzz[i]), d.mxy[i] = 0.5 * (d.mxy[i] + d.txy[i]);
        d.mxz[i] = 0.5 * (d.mxz[i] + d.txz[i]), d.myz[i] = 0.5 * (d.myz[i] + d.tyz[i]);
    }
}

void compute_sph_rates(const SphModel& m, const particles::ParticleState& s,
                       const particles::ParticleTags& tags, const particles::DerivedFields& d,
                       const neighbors::VerletList& list, particles::Rates& r, RatePass pass) {
    static_assert(neighbors::Cluster::capacity == lane_count);
    const std::size_t n = s.size();
    const PairInputs in{s.x.data(),   s.y.data(),   s.z.data(),       s.vx.data(),  s.vy.data(),
                        s.vz.data(),  s.rho.data(), tags.mass.data(), d.h.data(),   d.c.data(),
                        d.vol.data(), d.txx.data(), d.tyy.data(),     d.tzz.data(), d.txy.data(),
                        d.txz.data(), d.tyz.data(), d.mxx.data(),     d.myy.data(), d.mzz.data(),
                        d.mxy.data(), d.mxz.data(), d.myz.data()};
    const ClusterRates rates_of = select_cluster_rates(m, pass);
    const std::size_t clusters = list.cluster_count();
#pragma omp parallel if (n >= particles::parallel_threshold)
    {
#pragma omp for schedule(dynamic, 16) nowait
        for (std::size_t c = 0; c < clusters; ++c) {
            const std::uint32_t* nb = list.begin(c);
            rates_of(m, in, s, list.cluster(c), nb, static_cast<std::size_t>(list.end(c) - nb), r);
        }
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i)  // ghosts: no rates
            if (!tags.owned[i]) clear_rates(r, i, pass);
    }
}

}  // namespace tribosph::sph
