#include "model/lattice_builder.hpp"

#include <algorithm>
#include <cstdint>

namespace tribosph::model {
namespace {

/// Cells of [origin, origin + side) inside [0, n) along one axis.
long overlap(long origin, long side, long n) {
    return std::max(0L, std::min(origin + side, n) - origin);
}

/// Whether [origin, origin + side) meets [lo, hi).
bool meets(long origin, long side, long lo, long hi) {
    return origin < hi && lo < origin + side;
}

/// Calls emit(gid, i, j, k) for the cells of `block`, in Morton (Z-curve) order of the body's
/// lattice, with each cell's rank in that order among all the body's cells. Lattice neighbours,
/// which are the SPH neighbours, then lie close together in memory. The walk descends the
/// octree of the Morton key (child c: x + c&1, y + (c>>1)&1, z + (c>>2)&1 in ascending c) and
/// counts the cells of every cube outside the block without visiting them, so it costs the
/// block's cells, not the body's.
template <class Emit>
void morton_walk(const BodyLattice& lat, const CellBlock& block, Emit&& emit) {
    const auto& n = lat.cells;
    long side = 1;
    while (side < std::max({n[0], n[1], n[2]})) side *= 2;
    std::uint64_t rank = 0;
    auto visit = [&](auto&& self, long ox, long oy, long oz, long s) -> void {
        const long cells = overlap(ox, s, n[0]) * overlap(oy, s, n[1]) * overlap(oz, s, n[2]);
        if (cells == 0) return;
        if (!meets(ox, s, block.i_lo, block.i_hi) || !meets(oy, s, block.j_lo, block.j_hi)) {
            rank += static_cast<std::uint64_t>(cells);
            return;
        }
        if (s == 1) {
            emit(rank++, ox, oy, oz);
            return;
        }
        const long h = s / 2;
        for (long c = 0; c < 8; ++c)
            self(self, ox + (c & 1) * h, oy + ((c >> 1) & 1) * h, oz + ((c >> 2) & 1) * h, h);
    };
    if (!block.empty()) visit(visit, 0, 0, 0, side);
}

}  // namespace

LatticePart LatticePart::whole(const CgModel& cg) {
    LatticePart p;
    p.block[0] = {0, cg.substrate.cells[0], 0, cg.substrate.cells[1]};
    p.block[1] = {0, cg.slider.cells[0], 0, cg.slider.cells[1]};
    return p;
}

std::size_t LatticePart::count(const CgModel& cg) const {
    std::size_t n = 0;
    const BodyLattice* lattices[2] = {&cg.substrate, &cg.slider};
    for (std::size_t b = 0; b < 2; ++b) {
        const CellBlock& c = block[b];
        if (c.empty()) continue;
        n +=
            static_cast<std::size_t>((c.i_hi - c.i_lo) * (c.j_hi - c.j_lo) * lattices[b]->cells[2]);
    }
    return n;
}

void build_lattice(const CgModel& cg, const ModelParams& params, const LatticePart& part,
                   particles::ParticleState& state, particles::ParticleTags& tags) {
    using particles::Body;
    const std::size_t n = part.count(cg);
    state.resize(n);
    tags = particles::ParticleTags{};
    tags.gid.resize(n);
    tags.owned.assign(n, 1);
    tags.mass.assign(n, cg.m_cg_kg);
    tags.body.resize(n);
    tags.layer.resize(n);
    tags.fixed.assign(n, 0);
    const double a = cg.a_cg_m;
    const double slider_z0 =
        (static_cast<double>(cg.substrate.cells[2]) - 0.5 + params.gap_a_cg) * a;
    const double slider_x0 = params.slider_x_offset_um * 1e-6 + 0.5 * a;

    std::size_t idx = 0;
    auto place = [&](const BodyLattice& lat, Body body, std::uint64_t first_gid, double x_start,
                     double z_start) {
        morton_walk(lat, part.block[static_cast<std::size_t>(body)],
                    [&](std::uint64_t rank, long i, long j, long k) {
                        tags.gid[idx] = static_cast<std::uint32_t>(first_gid + rank);
                        state.x[idx] = x_start + static_cast<double>(i) * a;
                        state.y[idx] = (static_cast<double>(j) + 0.5) * a;
                        state.z[idx] = z_start + static_cast<double>(k) * a;
                        tags.body[idx] = body;
                        tags.layer[idx] = static_cast<std::int32_t>(k);
                        if (body == Body::substrate && k < params.fixed_substrate_layers)
                            tags.fixed[idx] = 1;
                        ++idx;
                    });
    };
    place(cg.substrate, Body::substrate, 0, 0.5 * a, 0.5 * a);
    place(cg.slider, Body::slider, static_cast<std::uint64_t>(cg.substrate.count()), slider_x0,
          slider_z0);
    tags.x0 = state.x;
    tags.y0 = state.y;
    tags.z0 = state.z;
    list_layers(cg, tags);
}

void list_layers(const CgModel& cg, particles::ParticleTags& tags) {
    tags.slider_bottom.clear();
    tags.substrate_top.clear();
    tags.slider_top.clear();
    const long substrate_top = cg.substrate.cells[2] - 1, slider_top = cg.slider.cells[2] - 1;
    for (std::size_t i = 0; i < tags.body.size(); ++i) {
        if (!tags.owned[i]) continue;
        const auto id = static_cast<std::uint32_t>(i);
        if (!tags.is_slider(i)) {
            if (tags.layer[i] == substrate_top) tags.substrate_top.push_back(id);
            continue;
        }
        if (tags.layer[i] == 0) tags.slider_bottom.push_back(id);
        if (tags.layer[i] == slider_top) tags.slider_top.push_back(id);
    }
}

}  // namespace tribosph::model
