#include "analysis/observables.hpp"

#include <vector>

#include "forces/external_forces.hpp"

namespace tribosph::analysis {

Observables observe(const forces::ForceModel& m, const particles::ParticleState& s,
                    const particles::ParticleTags& tags, const particles::Rates& r,
                    const parallel::Communicator& comm) {
    Observables o;
    const double drive_offset = m.velocity * s.time;
    const double load_each = forces::load_per_particle(m);
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!tags.owned[i]) continue;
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
    for (const std::uint32_t i : tags.slider_bottom) {  // owned particles only
        const auto f = forces::pt_spring_force(m.K, drive_offset, tags.x0[i], tags.y0[i],
                                               tags.z0[i], s.x[i], s.y[i], s.z[i]);
        o.F_fri_spring += f[0];
        o.F_nor_spring += f[2];
        o.F_fri_interface += r.fx_int[i];
        o.F_nor_interface += r.fz_int[i];
        o.bottom_vx += s.vx[i];
    }
    // Sums over the ranks (each held its owned particles).
    std::vector<double> sums = {
        o.F_fri_spring,    o.F_nor_spring,      o.F_fri_interface,
        o.F_nor_interface, o.bottom_vx,         static_cast<double>(tags.slider_bottom.size()),
        o.kinetic,         o.internal,          o.spring,
        o.power_drive,     o.power_dissipation, o.power_load,
        o.power_interface, o.power_viscosity};
    comm.sum(sums);
    o.F_fri_spring = sums[0], o.F_nor_spring = sums[1];
    o.F_fri_interface = sums[2], o.F_nor_interface = sums[3];
    const double bottom_count = sums[5];
    o.bottom_vx = bottom_count > 0 ? sums[4] / bottom_count : 0.0;
    o.kinetic = sums[6], o.internal = sums[7], o.spring = sums[8];
    o.power_drive = sums[9], o.power_dissipation = sums[10], o.power_load = sums[11];
    o.power_interface = sums[12], o.power_viscosity = sums[13];
    o.F_fri = o.F_fri_spring + o.F_fri_interface;
    o.F_nor = o.F_nor_spring + o.F_nor_interface;
    o.cof = o.F_fri / o.F_nor;
    return o;
}

}  // namespace tribosph::analysis
