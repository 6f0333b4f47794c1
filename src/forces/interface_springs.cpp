#include "forces/interface_springs.hpp"

#include <algorithm>
#include <numeric>

#include "parallel/bounding_box.hpp"

namespace tribosph::forces {
namespace {

using parallel::BoundingBox;

/// One layer's particles as rows of (gid, x, y, z, h).
constexpr std::size_t kWidth = 5;

void pack(const particles::ParticleState& s, const particles::ParticleTags& tags,
          const particles::DerivedFields& d, std::uint32_t i, std::vector<double>& out) {
    out.insert(out.end(), {static_cast<double>(tags.gid[i]), s.x[i], s.y[i], s.z[i], d.h[i]});
}

}  // namespace

void InterfaceSprings::Layer::resize(std::size_t n) {
    gid.resize(n);
    owned.resize(n);
    for (auto* v : {&x, &y, &z, &h}) v->resize(n);
    for (auto* v : {&fx, &fy, &fz}) v->assign(n, 0.0);
}

std::size_t InterfaceSprings::Layer::slot(std::uint32_t g) const {
    return static_cast<std::size_t>(std::lower_bound(gid.begin(), gid.end(), g) - gid.begin());
}

double InterfaceSprings::gather(const ForceModel& m, const particles::ParticleState& s,
                                const particles::ParticleTags& tags,
                                const particles::DerivedFields& d,
                                const parallel::Communicator& comm, neighbors::GridFrame& frame) {
    // What every rank tells the others: the boxes of its two layers and their largest h.
    const std::vector<std::uint32_t>* members[2] = {&tags.substrate_top, &tags.slider_bottom};
    BoundingBox own[2];
    double h_max = 0;
    for (int l = 0; l < 2; ++l)
        for (const std::uint32_t i : *members[l]) {
            own[l].add(s.x[i], s.y[i], s.z[i]);
            h_max = std::max(h_max, d.h[i]);
        }
    std::vector<double> mine;
    for (const BoundingBox& b : own) b.append_to(mine);
    mine.push_back(h_max);
    constexpr std::size_t row = 13;
    const std::vector<double> all = comm.all_gather(mine);
    const auto ranks = static_cast<std::size_t>(comm.size());

    BoundingBox whole_top;
    for (std::size_t r = 0; r < ranks; ++r) {
        h_max = std::max(h_max, all[row * r + 12]);
        const BoundingBox top = BoundingBox::from_row(all.data() + row * r);
        if (top.empty()) continue;
        whole_top.add(top.lo[0], top.lo[1], top.lo[2]);
        whole_top.add(top.hi[0], top.hi[1], top.hi[2]);
    }
    frame = {whole_top.lo, whole_top.hi};
    const double reach = m.range == InterfaceRange::pair_h ? h_max : m.pair_a_cg;

    // To each other rank: this rank's particles of each layer within reach of its other layer,
    // as blocks of (layer, count, rows).
    const double r2 = reach * reach;
    std::vector<double> send;
    std::vector<std::size_t> counts(ranks), received;
    for (std::size_t r = 0; r < ranks; ++r) {
        const std::size_t first = send.size();
        for (int l = 0; l < 2 && static_cast<int>(r) != comm.rank(); ++l) {
            const BoundingBox other = BoundingBox::from_row(all.data() + row * r + 6 * (1 - l));
            if (own[l].distance2(other, m.periodic) > r2) continue;
            send.push_back(static_cast<double>(l));
            const std::size_t count_at = send.size();
            send.push_back(0.0);
            for (const std::uint32_t i : *members[l])
                if (BoundingBox::point(s.x[i], s.y[i], s.z[i]).distance2(other, m.periodic) <= r2)
                    pack(s, tags, d, i, send);
            send[count_at] = static_cast<double>((send.size() - count_at - 1) / kWidth);
        }
        counts[r] = send.size() - first;
    }
    const std::vector<double> from = comm.exchange(send, counts, received);

    // Each layer: own particles and received ones, by global id.
    for (int l = 0; l < 2; ++l) {
        std::vector<double> rows;  // gid, x, y, z, h, owned
        for (const std::uint32_t i : *members[l]) {
            pack(s, tags, d, i, rows);
            rows.push_back(1.0);
        }
        for (std::size_t k = 0; k < from.size();) {
            const int layer = static_cast<int>(from[k]);
            const auto count = static_cast<std::size_t>(from[k + 1]);
            k += 2;
            for (std::size_t n = 0; n < count; ++n, k += kWidth) {
                if (layer != l) continue;
                rows.insert(rows.end(), from.begin() + static_cast<long>(k),
                            from.begin() + static_cast<long>(k + kWidth));
                rows.push_back(0.0);
            }
        }
        constexpr std::size_t w = kWidth + 1;
        std::vector<std::size_t> order(rows.size() / w);
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return rows[a * w] < rows[b * w]; });
        Layer& layer = l == 0 ? substrate_ : slider_;
        layer.resize(order.size());
        for (std::size_t n = 0; n < order.size(); ++n) {
            const double* p = rows.data() + order[n] * w;
            layer.gid[n] = static_cast<std::uint32_t>(p[0]);
            layer.x[n] = p[1], layer.y[n] = p[2], layer.z[n] = p[3], layer.h[n] = p[4];
            layer.owned[n] = p[5] != 0.0;
        }
    }
    return reach;
}

std::size_t InterfaceSprings::apply(const ForceModel& m, const particles::ParticleState& s,
                                    const particles::ParticleTags& tags,
                                    const particles::DerivedFields& d, particles::Rates& r,
                                    const parallel::Communicator& comm) {
    neighbors::GridFrame frame;
    const double reach = gather(m, s, tags, d, comm, frame);
    Layer &top = substrate_, &bottom = slider_;
    std::uint64_t contacts = 0;  // of this rank's own bottom particles
    if (!top.gid.empty() && !bottom.gid.empty()) {
        std::vector<std::uint32_t> ids(top.gid.size());
        std::iota(ids.begin(), ids.end(), 0u);
        grid_.build(top.x, top.y, top.z, ids, reach, m.periodic, &frame);
        for (std::size_t i = 0; i < bottom.gid.size(); ++i) {
            grid_.for_each_candidate(bottom.x[i], bottom.y[i], bottom.z[i], [&](std::uint32_t j) {
                const double range = m.range == InterfaceRange::pair_h
                                         ? 0.5 * (bottom.h[i] + top.h[j])
                                         : m.pair_a_cg;
                const double dx = m.periodic.dx(bottom.x[i] - top.x[j]);
                const double dy = m.periodic.dy(bottom.y[i] - top.y[j]);
                const double dz = bottom.z[i] - top.z[j];
                if (dx * dx + dy * dy + dz * dz >= range * range) return;
                contacts += bottom.owned[i];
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
    return static_cast<std::size_t>(comm.sum(contacts));
}

}  // namespace tribosph::forces
