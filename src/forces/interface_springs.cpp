#include "forces/interface_springs.hpp"

#include <algorithm>
#include <numeric>

namespace tribosph::forces {

void InterfaceSprings::Layer::resize(std::size_t n) {
    gid.resize(n);
    for (auto* v : {&x, &y, &z, &h}) v->resize(n);
    for (auto* v : {&fx, &fy, &fz}) v->assign(n, 0.0);
}

std::size_t InterfaceSprings::Layer::slot(std::uint32_t g) const {
    return static_cast<std::size_t>(std::lower_bound(gid.begin(), gid.end(), g) - gid.begin());
}

void InterfaceSprings::gather(const particles::ParticleState& s,
                              const particles::ParticleTags& tags,
                              const particles::DerivedFields& d,
                              const parallel::Communicator& comm) {
    constexpr std::size_t width = 6;  // layer (0 substrate, 1 slider), gid, x, y, z, h
    std::vector<double> mine;
    auto pack = [&](const std::vector<std::uint32_t>& members, double layer) {
        for (const std::uint32_t i : members)
            mine.insert(mine.end(),
                        {layer, static_cast<double>(tags.gid[i]), s.x[i], s.y[i], s.z[i], d.h[i]});
    };
    pack(tags.substrate_top, 0.0);
    pack(tags.slider_bottom, 1.0);
    const std::vector<double> all = comm.all_gather(mine);

    for (int which = 0; which < 2; ++which) {
        std::vector<std::size_t> rows;
        for (std::size_t k = 0; k < all.size(); k += width)
            if (all[k] == static_cast<double>(which)) rows.push_back(k);
        std::sort(rows.begin(), rows.end(),
                  [&](std::size_t a, std::size_t b) { return all[a + 1] < all[b + 1]; });
        Layer& l = which == 0 ? substrate_ : slider_;
        l.resize(rows.size());
        for (std::size_t n = 0; n < rows.size(); ++n) {
            const double* row = all.data() + rows[n];
            l.gid[n] = static_cast<std::uint32_t>(row[1]);
            l.x[n] = row[2], l.y[n] = row[3], l.z[n] = row[4], l.h[n] = row[5];
        }
    }
}

std::size_t InterfaceSprings::apply(const ForceModel& m, const particles::ParticleState& s,
                                    const particles::ParticleTags& tags,
                                    const particles::DerivedFields& d, particles::Rates& r,
                                    const parallel::Communicator& comm) {
    gather(s, tags, d, comm);
    Layer &top = substrate_, &bottom = slider_;
    std::size_t contacts = 0;
    if (!top.gid.empty() && !bottom.gid.empty()) {
        double reach = m.a_cg;
        if (m.range == InterfaceRange::pair_h) {
            reach = std::max(*std::max_element(top.h.begin(), top.h.end()),
                             *std::max_element(bottom.h.begin(), bottom.h.end()));
        }
        std::vector<std::uint32_t> ids(top.gid.size());
        std::iota(ids.begin(), ids.end(), 0u);
        grid_.build(top.x, top.y, top.z, ids, reach, m.periodic);
        for (std::size_t i = 0; i < bottom.gid.size(); ++i) {
            grid_.for_each_candidate(bottom.x[i], bottom.y[i], bottom.z[i], [&](std::uint32_t j) {
                const double range =
                    m.range == InterfaceRange::pair_h ? 0.5 * (bottom.h[i] + top.h[j]) : m.a_cg;
                const double dx = bottom.x[i] - top.x[j], dz = bottom.z[i] - top.z[j];
                const double dy = m.periodic.separation(bottom.y[i] - top.y[j]);
                if (dx * dx + dy * dy + dz * dz >= range * range) return;
                ++contacts;
                const Vec3 f = interface_spring_force(m.k_interface, range, dx, dy, dz);
                bottom.fx[i] += f[0], bottom.fy[i] += f[1], bottom.fz[i] += f[2];
                top.fx[j] -= f[0], top.fy[j] -= f[1], top.fz[j] -= f[2];
            });
        }
    }
    auto scatter = [&](const std::vector<std::uint32_t>& members, const Layer& l) {
        for (const std::uint32_t i : members) {
            const std::size_t k = l.slot(tags.gid[i]);
            r.fx_int[i] = l.fx[k], r.fy_int[i] = l.fy[k], r.fz_int[i] = l.fz[k];
        }
    };
    scatter(tags.substrate_top, top);
    scatter(tags.slider_bottom, bottom);
    return contacts;
}

}  // namespace tribosph::forces
