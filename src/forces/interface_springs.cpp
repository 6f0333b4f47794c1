#include "forces/interface_springs.hpp"

#include <algorithm>

namespace tribosph::forces {

std::size_t InterfaceSprings::apply(const ForceModel& m, const particles::ParticleState& s,
                                    const particles::ParticleTags& tags,
                                    const particles::DerivedFields& d, particles::Rates& r) {
    for (const std::uint32_t j : tags.substrate_top) r.fx_int[j] = r.fy_int[j] = r.fz_int[j] = 0.0;
    for (const std::uint32_t i : tags.slider_bottom) r.fx_int[i] = r.fy_int[i] = r.fz_int[i] = 0.0;
    if (tags.substrate_top.empty() || tags.slider_bottom.empty()) return 0;

    double reach = m.a_cg;
    if (m.range == InterfaceRange::pair_h) {
        reach = 0;
        for (const std::uint32_t j : tags.substrate_top) reach = std::max(reach, d.h[j]);
        for (const std::uint32_t i : tags.slider_bottom) reach = std::max(reach, d.h[i]);
    }
    grid_.build(s.x, s.y, s.z, tags.substrate_top, reach, m.periodic);

    std::size_t contacts = 0;
    for (const std::uint32_t i : tags.slider_bottom) {
        grid_.for_each_candidate(s.x[i], s.y[i], s.z[i], [&](std::uint32_t j) {
            const double range =
                m.range == InterfaceRange::pair_h ? 0.5 * (d.h[i] + d.h[j]) : m.a_cg;
            const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j];
            const double dy = m.periodic.separation(s.y[i] - s.y[j]);
            if (dx * dx + dy * dy + dz * dz >= range * range) return;
            ++contacts;
            const Vec3 f = interface_spring_force(m.k_interface, range, dx, dy, dz);
            r.fx_int[i] += f[0], r.fy_int[i] += f[1], r.fz_int[i] += f[2];
            r.fx_int[j] -= f[0], r.fy_int[j] -= f[1], r.fz_int[j] -= f[2];
        });
    }
    return contacts;
}

}  // namespace tribosph::forces
