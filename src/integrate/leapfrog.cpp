#include "integrate/leapfrog.hpp"

#include <vector>

#include "particles/parallel_threshold.hpp"
#include "particles/particle_fields.hpp"

namespace tribosph::integrate {
namespace {

/// S of particle i without its trace.
inline void remove_trace(particles::ParticleState& s, std::size_t i) {
    const double third = (s.sxx[i] + s.syy[i] + s.szz[i]) / 3.0;
    s.sxx[i] -= third;
    s.syy[i] -= third;
    s.szz[i] -= third;
}

}  // namespace

void kick_into(const particles::ParticleState& from, const particles::Rates& r,
               const particles::ParticleTags& tags, double tau, bool evolve_fixed,
               particles::ParticleState& to) {
    const std::size_t n = from.size();
    particles::for_each_kicked_field(to, [n](auto& v) { v.resize(n); });  // no-op when sized
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        const bool fixed = tags.fixed[i] != 0;
        const bool velocity = !fixed, others = !fixed || evolve_fixed;
        to.vx[i] = velocity ? from.vx[i] + tau * r.ax[i] : from.vx[i];
        to.vy[i] = velocity ? from.vy[i] + tau * r.ay[i] : from.vy[i];
        to.vz[i] = velocity ? from.vz[i] + tau * r.az[i] : from.vz[i];
        to.rho[i] = others ? from.rho[i] + tau * r.drho[i] : from.rho[i];
        to.u[i] = others ? from.u[i] + tau * r.du[i] : from.u[i];
        to.sxx[i] = others ? from.sxx[i] + tau * r.dsxx[i] : from.sxx[i];
        to.syy[i] = others ? from.syy[i] + tau * r.dsyy[i] : from.syy[i];
        to.szz[i] = others ? from.szz[i] + tau * r.dszz[i] : from.szz[i];
        to.sxy[i] = others ? from.sxy[i] + tau * r.dsxy[i] : from.sxy[i];
        to.sxz[i] = others ? from.sxz[i] + tau * r.dsxz[i] : from.sxz[i];
        to.syz[i] = others ? from.syz[i] + tau * r.dsyz[i] : from.syz[i];
    }
}

void kick(particles::ParticleState& state, const particles::Rates& rates,
          const particles::ParticleTags& tags, double tau, bool evolve_fixed) {
    kick_into(state, rates, tags, tau, evolve_fixed, state);
}

void kick_velocity_and_drift(particles::ParticleState& s, const particles::Rates& r,
                             const particles::ParticleTags& tags, double kick_tau,
                             double drift_tau) {
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        if (tags.fixed[i]) continue;
        s.vx[i] += kick_tau * r.ax[i];
        s.vy[i] += kick_tau * r.ay[i];
        s.vz[i] += kick_tau * r.az[i];
        s.x[i] += drift_tau * s.vx[i];
        s.y[i] += drift_tau * s.vy[i];
        s.z[i] += drift_tau * s.vz[i];
    }
}

void kick_state_fields(particles::ParticleState& s, const particles::Rates& r,
                       const particles::ParticleTags& tags, double tau, bool evolve_fixed,
                       std::vector<double>& du_before) {
    const std::size_t n = s.size();
    du_before.resize(n);
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        const bool kicked = evolve_fixed || !tags.fixed[i];
        if (kicked) {
            s.rho[i] += tau * r.drho[i];
            s.sxx[i] += tau * r.dsxx[i];
            s.syy[i] += tau * r.dsyy[i];
            s.szz[i] += tau * r.dszz[i];
            s.sxy[i] += tau * r.dsxy[i];
            s.sxz[i] += tau * r.dsxz[i];
            s.syz[i] += tau * r.dsyz[i];
        }
        remove_trace(s, i);
        du_before[i] = r.du[i];
        if (kicked) s.u[i] += tau * r.du[i];
    }
}

void close_staggered_step(particles::ParticleState& s, particles::Rates& r,
                          const particles::ParticleTags& tags, const particles::DerivedFields& d,
                          double dt, bool evolve_fixed, const std::vector<double>& du_before,
                          const DampingClose& damping) {
    const std::size_t n = s.size();
    const double half = 0.5 * dt, gamma = damping.gamma;
    const double implicit_factor = 1.0 / (1.0 + half * gamma);
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        const bool fixed = tags.fixed[i] != 0;
        if (!fixed && damping.implicit) {
            // a^{n+1} = a_c − γ (v^{n+1/2} − V_ref) from add_forces: the damping at v^{n+1}
            const double ref_x = tags.is_slider(i) ? damping.slider_reference_vx : 0.0;
            const auto at_new_velocity = [&](double& a, double v, double ref) {
                const double a_c = a + gamma * (v - ref);
                const double v_new = (v + half * (a_c + gamma * ref)) * implicit_factor;
                a = a_c - gamma * (v_new - ref);
            };
            at_new_velocity(r.ax[i], s.vx[i], ref_x);
            at_new_velocity(r.ay[i], s.vy[i], 0.0);
            at_new_velocity(r.az[i], s.vz[i], 0.0);
        }
        if (!fixed) {
            const double heat =
                -half * (d.ax_visc[i] * r.ax[i] + d.ay_visc[i] * r.ay[i] + d.az_visc[i] * r.az[i]);
            r.du[i] += heat;
            r.du_visc[i] += heat;
        }
        if (evolve_fixed || !fixed) s.u[i] += dt * (r.du[i] - du_before[i]);
        if (fixed) continue;
        // the next step's start bracket, completed with a^{n+1} (sph::RatePass::accelerations)
        r.du_start[i] -=
            2.0 * dt *
            (r.ax[i] * d.ax_stress[i] + r.ay[i] * d.ay_stress[i] + r.az[i] * d.az_stress[i]);
        s.vx[i] += half * r.ax[i];
        s.vy[i] += half * r.ay[i];
        s.vz[i] += half * r.az[i];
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

void swap_kicked_fields(particles::ParticleState& a, particles::ParticleState& b) {
    a.vx.swap(b.vx), a.vy.swap(b.vy), a.vz.swap(b.vz);
    a.rho.swap(b.rho), a.u.swap(b.u);
    a.sxx.swap(b.sxx), a.syy.swap(b.syy), a.szz.swap(b.szz);
    a.sxy.swap(b.sxy), a.sxz.swap(b.sxz), a.syz.swap(b.syz);
}

void copy_state(const particles::ParticleState& from, particles::ParticleState& to) {
    std::vector<const particles::Field*> source;
    std::vector<particles::Field*> target;
    particles::for_each_field(from, [&](const auto& v) { source.push_back(&v); });
    particles::for_each_field(to, [&](auto& v) { target.push_back(&v); });
    to.time = from.time;
    const auto fields = static_cast<long>(source.size());
#pragma omp parallel for schedule(static) if (from.size() >= particles::parallel_threshold)
    for (long k = 0; k < fields; ++k) *target[k] = *source[k];  // one array per thread at a time
}

void project_traceless(particles::ParticleState& s) {
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) remove_trace(s, i);
}

}  // namespace tribosph::integrate
