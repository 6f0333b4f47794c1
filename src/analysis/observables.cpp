#include "analysis/observables.hpp"

#include <array>
#include <vector>

#include "analysis/compensated_sum.hpp"
#include "forces/external_forces.hpp"
#include "particles/parallel_threshold.hpp"

namespace tribosph::analysis {

namespace {

/// The sums of observe(), each compensated; in the order of Observables.
enum Sum {
    F_fri_spring,
    F_nor_spring,
    F_fri_interface,
    F_nor_interface,
    bottom_vx,
    bottom_count,
    contact_count,
    kinetic,
    internal,
    spring,
    power_drive,
    power_dissipation,
    power_load,
    power_interface,
    power_viscosity,
    n_sums
};

}  // namespace

Observables observe(const forces::ForceModel& m, const particles::ParticleState& s,
                    const particles::ParticleTags& tags, const particles::Rates& r,
                    const parallel::Communicator& comm) {
    const double drive_offset = m.drive_travel(s.time), drive_velocity = m.drive_velocity(s.time);
    const double load_each = forces::load_per_particle(m);
    // Each thread sums its contiguous share of the particles; the shares' sums are added in
    // the threads' order (the same totals for a given thread count).
    using Sums = std::array<CompensatedSum, n_sums>;
    const std::size_t n = s.size();
    const auto shares =
        particles::parts_by_thread_share<Sums>(n, [&](std::size_t first, std::size_t last) {
            Sums sum;
            for (std::size_t i = first; i < last; ++i) {
                if (!tags.owned[i]) continue;
                const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i];
                sum[kinetic].add(0.5 * tags.mass[i] * v2);
                sum[internal].add(tags.mass[i] * s.u[i]);
                sum[power_viscosity].add(tags.mass[i] * r.du_visc[i]);
                sum[power_interface].add(r.fx_int[i] * s.vx[i] + r.fy_int[i] * s.vy[i] +
                                         r.fz_int[i] * s.vz[i]);
                if (tags.fixed[i]) continue;
                const bool slider = tags.is_slider(i);
                const auto f_dis = forces::dissipation_force(tags.mass[i], m.gamma_dis,
                                                             slider ? drive_velocity : 0.0, s.vx[i],
                                                             s.vy[i], s.vz[i]);
                sum[power_dissipation].add(f_dis[0] * s.vx[i] + f_dis[1] * s.vy[i] +
                                           f_dis[2] * s.vz[i]);
                if (!slider) continue;
                const auto f = forces::drive_spring_force(m, drive_offset, tags, s, i);
                const double dx = tags.x0[i] + drive_offset - s.x[i], dy = tags.y0[i] - s.y[i],
                             dz = tags.z0[i] - s.z[i];
                const auto& on = m.spring_axes;
                sum[spring].add(0.5 * m.K * (dx * dx * on[0] + dy * dy * on[1] + dz * dz * on[2]));
                sum[power_drive].add(drive_velocity * f[0]);
                if (forces::carries_load(m, tags, i)) sum[power_load].add(-load_each * s.vz[i]);
            }
            return sum;
        });
    Sums sum = shares.front();
    for (std::size_t t = 1; t < shares.size(); ++t)
        for (int k = 0; k < n_sums; ++k) sum[k].add(shares[t][k]);
    for (const std::uint32_t i : tags.slider_bottom) {  // owned particles only
        const auto f = forces::drive_spring_force(m, drive_offset, tags, s, i);
        sum[F_fri_spring].add(f[0]);
        sum[F_nor_spring].add(f[2]);
        sum[F_fri_interface].add(r.fx_int[i]);
        sum[F_nor_interface].add(r.fz_int[i]);
        sum[bottom_vx].add(s.vx[i]);
        sum[bottom_count].add(1.0);
        if (r.fx_int[i] != 0.0 || r.fy_int[i] != 0.0 || r.fz_int[i] != 0.0)
            sum[contact_count].add(1.0);
    }
    // Over the ranks (each summed its owned particles): sums and compensations alike.
    std::vector<double> parts(2 * n_sums);
    for (int k = 0; k < n_sums; ++k)
        parts[2 * k] = sum[k].sum, parts[2 * k + 1] = sum[k].compensation;
    comm.sum(parts);
    auto total = [&](Sum k) { return parts[2 * k] + parts[2 * k + 1]; };

    Observables o;
    o.F_fri_spring = total(F_fri_spring), o.F_nor_spring = total(F_nor_spring);
    o.F_fri_interface = total(F_fri_interface), o.F_nor_interface = total(F_nor_interface);
    const double count = total(bottom_count);
    o.bottom_vx = count > 0 ? total(bottom_vx) / count : 0.0;
    o.contact_particles = total(contact_count);
    o.kinetic = total(kinetic), o.internal = total(internal), o.spring = total(spring);
    o.power_drive = total(power_drive), o.power_dissipation = total(power_dissipation);
    o.power_load = total(power_load), o.power_interface = total(power_interface);
    o.power_viscosity = total(power_viscosity);
    o.F_fri = o.F_fri_spring + o.F_fri_interface;
    o.F_nor = o.F_nor_spring + o.F_nor_interface;
    o.cof = o.F_fri / o.F_nor;
    return o;
}

}  // namespace tribosph::analysis
