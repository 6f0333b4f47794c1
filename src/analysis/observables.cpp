#include "analysis/observables.hpp"

#include "forces/external_forces.hpp"

namespace tribosph::analysis {

Observables observe(const forces::ForceModel& m, const particles::ParticleState& s,
                    const particles::ParticleTags& tags, const particles::Rates& r) {
    Observables o;
    const double drive_offset = m.velocity * s.time;
    const std::size_t n_loaded = forces::loaded_particle_count(m, tags);
    const double load_each = n_loaded > 0 ? m.load / static_cast<double>(n_loaded) : 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
        o.kinetic += 0.5 * tags.mass[i] * v2;
        o.internal += tags.mass[i] * s.u[i];
        o.power_viscosity += tags.mass[i] * r.du_visc[i];
        o.power_interface += r.fx_int[i] * s.vx[i] + r.fy_int[i] * s.vy[i] + r.fz_int[i] * s.vz[i];
        if (tags.fixed[i]) continue;
        const bool slider = tags.is_slider(i);
        const auto f_dis = forces::dissipation_force(
            tags.mass[i], m.gamma_dis, slider ? m.velocity : 0.0, s.vx[i], s.vy[i], s.vz[i]);
        o.power_dissipation += f_dis[0] * s.vx[i] + f_dis[1] * s.vy[i] + f_dis[2] * s.vz[i];
        if (!slider) continue;
        const auto f = forces::pt_spring_force(m.K, drive_offset, tags.x0[i], tags.y0[i],
                                               tags.z0[i], s.x[i], s.y[i], s.z[i]);
        const double dx = tags.x0[i] + drive_offset - s.x[i], dy = tags.y0[i] - s.y[i],
                     dz = tags.z0[i] - s.z[i];
        o.spring += 0.5 * m.K * (dx * dx + dy * dy + dz * dz);
        o.power_drive += m.velocity * f[0];
        if (forces::carries_load(m, tags, i)) o.power_load -= load_each * s.vz[i];
    }
    for (const std::uint32_t i : tags.slider_bottom) {
        const auto f = forces::pt_spring_force(m.K, drive_offset, tags.x0[i], tags.y0[i],
                                               tags.z0[i], s.x[i], s.y[i], s.z[i]);
        o.F_fri_spring += f[0];
        o.F_nor_spring += f[2];
        o.F_fri_interface += r.fx_int[i];
        o.F_nor_interface += r.fz_int[i];
        o.bottom_vx += s.vx[i];
    }
    o.F_fri = o.F_fri_spring + o.F_fri_interface;
    o.F_nor = o.F_nor_spring + o.F_nor_interface;
    o.cof = o.F_fri / o.F_nor;
    if (!tags.slider_bottom.empty()) o.bottom_vx /= static_cast<double>(tags.slider_bottom.size());
    return o;
}

}  // namespace tribosph::analysis
