#include "forces/external_forces.hpp"

#include <algorithm>

#include "particles/parallel_threshold.hpp"

namespace tribosph::forces {

void distribute_load(ForceModel& m, const particles::ParticleTags& t,
                     const parallel::Communicator& comm) {
    int top = -1;
    for (std::size_t i = 0; i < t.body.size(); ++i)
        if (t.is_slider(i)) top = std::max(top, static_cast<int>(t.layer[i]));
    m.slider_top_layer = comm.max(top);
    std::uint64_t loaded = 0;
    for (std::size_t i = 0; i < t.body.size(); ++i) loaded += carries_load(m, t, i);
    m.loaded_count = static_cast<std::size_t>(comm.sum(loaded));
}

void add_external_accelerations(const ForceModel& m, const particles::ParticleState& s,
                                const particles::ParticleTags& tags, particles::Rates& r) {
    const std::size_t n = s.size();
    const double load_each = load_per_particle(m);
    const double drive_offset = m.drive_travel(s.time), drive_velocity = m.drive_velocity(s.time);
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        if (tags.fixed[i]) {
            r.ax[i] = r.ay[i] = r.az[i] = 0.0;
            continue;
        }
        const bool slider = tags.is_slider(i);
        Vec3 f = dissipation_force(tags.mass[i], m.gamma_dis, slider ? drive_velocity : 0.0,
                                   s.vx[i], s.vy[i], s.vz[i]);
        if (slider) {
            const Vec3 spring = drive_spring_force(m, drive_offset, tags, s, i);
            for (int k = 0; k < 3; ++k) f[k] += spring[k];
            if (carries_load(m, tags, i)) f[2] -= load_each;
        }
        const double inv_m = 1.0 / tags.mass[i];
        r.ax[i] += (f[0] + r.fx_int[i]) * inv_m;
        r.ay[i] += (f[1] + r.fy_int[i]) * inv_m;
        r.az[i] += (f[2] + r.fz_int[i]) * inv_m;
    }
}

}  // namespace tribosph::forces
