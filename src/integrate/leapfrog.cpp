#include "integrate/leapfrog.hpp"

#include "particles/parallel_threshold.hpp"

namespace tribosph::integrate {

void kick(particles::ParticleState& s, const particles::Rates& r,
          const particles::ParticleTags& tags, double tau, bool evolve_fixed) {
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        const bool fixed = tags.fixed[i] != 0;
        if (!fixed) {
            s.vx[i] += tau * r.ax[i];
            s.vy[i] += tau * r.ay[i];
            s.vz[i] += tau * r.az[i];
        }
        if (fixed && !evolve_fixed) continue;
        s.rho[i] += tau * r.drho[i];
        s.u[i] += tau * r.du[i];
        s.sxx[i] += tau * r.dsxx[i];
        s.syy[i] += tau * r.dsyy[i];
        s.szz[i] += tau * r.dszz[i];
        s.sxy[i] += tau * r.dsxy[i];
        s.sxz[i] += tau * r.dsxz[i];
        s.syz[i] += tau * r.dsyz[i];
    }
}

void drift(particles::ParticleState& s, const particles::ParticleTags& tags, double tau) {
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        if (tags.fixed[i]) continue;
        s.x[i] += tau * s.vx[i];
        s.y[i] += tau * s.vy[i];
        s.z[i] += tau * s.vz[i];
    }
}

void copy_kicked_fields(const particles::ParticleState& from, particles::ParticleState& to) {
    to.vx = from.vx, to.vy = from.vy, to.vz = from.vz;
    to.rho = from.rho, to.u = from.u;
    to.sxx = from.sxx, to.syy = from.syy, to.szz = from.szz;
    to.sxy = from.sxy, to.sxz = from.sxz, to.syz = from.syz;
}

void project_traceless(particles::ParticleState& s) {
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        const double third = (s.sxx[i] + s.syy[i] + s.szz[i]) / 3.0;
        s.sxx[i] -= third;
        s.syy[i] -= third;
        s.szz[i] -= third;
    }
}

}  // namespace tribosph::integrate
