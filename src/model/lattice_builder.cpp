#include "model/lattice_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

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
void morton_walk(const std::array<long, 3>& n, const CellBlock& block, Emit&& emit) {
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

/// The Morton key of lattice indices (i, j, k) < 2^21: their bits interleaved, i lowest (the
/// order of morton_walk's children).
std::uint64_t morton_key(long i, long j, long k) {
    std::uint64_t key = 0;
    for (int bit = 0; bit < 21; ++bit) {
        key |= static_cast<std::uint64_t>((i >> bit) & 1) << (3 * bit);
        key |= static_cast<std::uint64_t>((j >> bit) & 1) << (3 * bit + 1);
        key |= static_cast<std::uint64_t>((k >> bit) & 1) << (3 * bit + 2);
    }
    return key;
}

/// Whether column c of a carved body lies in the columns of `block` (its grid of spacing a).
bool in_columns(const BodyColumns& cols, std::size_t c, double a, const CellBlock& block) {
    const auto i = static_cast<long>(std::floor(cols.x[c] / a));
    const auto j = static_cast<long>(std::floor(cols.y[c] / a));
    return i >= block.i_lo && i < block.i_hi && j >= block.j_lo && j < block.j_hi;
}

/// Calls emit(rank, c, k) for the carved body's particles (column c, layer k) in the columns of
/// `block`, in ascending Morton order of their lattice indices (i_c, j_c, k), with each
/// particle's rank in that order among all the body's particles.
template <class Emit>
void carved_walk(const BodyModel& body, const CellBlock& block, Emit&& emit) {
    const BodyColumns& cols = *body.columns;
    struct Site {
        std::uint64_t key;
        std::uint32_t column;
        std::int32_t k;
    };
    std::vector<Site> sites;
    sites.reserve(static_cast<std::size_t>(cols.particles()));
    for (std::size_t c = 0; c < cols.size(); ++c)
        for (std::int32_t k = cols.k_lo[c]; k < cols.k_hi[c]; ++k)
            sites.push_back(
                {morton_key(cols.i[c], cols.j[c], k), static_cast<std::uint32_t>(c), k});
    std::sort(sites.begin(), sites.end(),
              [](const Site& a, const Site& b) { return a.key < b.key; });
    if (block.empty()) return;
    for (std::size_t rank = 0; rank < sites.size(); ++rank)
        if (in_columns(cols, sites[rank].column, body.a_cg_m, block))
            emit(rank, sites[rank].column, static_cast<long>(sites[rank].k));
}

/// Particles of `body` in the columns of `block`.
std::size_t count_in(const BodyModel& body, const CellBlock& block) {
    if (block.empty()) return 0;
    if (!body.columns)
        return static_cast<std::size_t>((block.i_hi - block.i_lo) * (block.j_hi - block.j_lo)) *
               static_cast<std::size_t>(body.cells[2]);
    const BodyColumns& cols = *body.columns;
    std::size_t n = 0;
    for (std::size_t c = 0; c < cols.size(); ++c)
        if (in_columns(cols, c, body.a_cg_m, block))
            n += static_cast<std::size_t>(cols.k_hi[c] - cols.k_lo[c]);
    return n;
}

}  // namespace

LatticePart LatticePart::whole(const CgModel& cg) {
    LatticePart p;
    p.block[0] = {0, cg.substrate.cells[0], 0, cg.substrate.cells[1]};
    p.block[1] = {0, cg.slider.cells[0], 0, cg.slider.cells[1]};
    return p;
}

std::size_t LatticePart::count(const CgModel& cg) const {
    return count_in(cg.substrate, block[0]) + count_in(cg.slider, block[1]);
}

void build_lattice(const CgModel& cg, const ModelParams& params, const LatticePart& part,
                   particles::ParticleState& state, particles::ParticleTags& tags) {
    using particles::Body;
    const std::size_t n = part.count(cg);
    state.resize(n);
    tags = particles::ParticleTags{};
    tags.gid.resize(n);
    tags.owned.assign(n, 1);
    tags.mass.resize(n);
    tags.body.resize(n);
    tags.layer.resize(n);
    tags.fixed.assign(n, 0);
    tags.surface.assign(n, 0);
    const double a_sub = cg.substrate.a_cg_m, a_sl = cg.slider.a_cg_m;
    // The gap in the mean of the two a_CG (for equal bodies exactly gap_a_cg a_CG).
    const double gap = params.gap_a_cg * (0.5 * (a_sub + a_sl) / a_sub);
    const double slider_z0 = (static_cast<double>(cg.substrate.cells[2]) - 0.5 + gap) * a_sub;
    const double slider_x_edge = params.slider_x_offset_um * 1e-6;

    std::size_t idx = 0;
    auto tag = [&](std::uint64_t gid, Body body, long k, double mass, bool surface) {
        tags.gid[idx] = static_cast<std::uint32_t>(gid);
        tags.body[idx] = body;
        tags.layer[idx] = static_cast<std::int32_t>(k);
        tags.mass[idx] = mass;
        tags.surface[idx] = surface ? 1 : 0;
        if (body == Body::substrate && k < params.fixed_substrate_layers) tags.fixed[idx] = 1;
        ++idx;
    };
    // A body: its particles from the edge x_edge, its lowest layer at z_start. Its surface
    // toward the other body: the lowest particle of a column (the slider) or the highest (the
    // substrate).
    auto place = [&](const BodyModel& b, Body body, std::uint64_t first_gid, double x_edge,
                     double z_start) {
        const double a = b.a_cg_m;
        const bool slider = body == Body::slider;
        const CellBlock& block = part.block[static_cast<std::size_t>(body)];
        if (!b.columns) {
            const long top = b.cells[2] - 1;
            morton_walk(b.cells, block, [&](std::uint64_t rank, long i, long j, long k) {
                state.x[idx] = x_edge + 0.5 * a + static_cast<double>(i) * a;
                state.y[idx] = (static_cast<double>(j) + 0.5) * a;
                state.z[idx] = z_start + static_cast<double>(k) * a;
                tag(first_gid + rank, body, k, b.m_cg_kg, slider ? k == 0 : k == top);
            });
            return;
        }
        const BodyColumns& cols = *b.columns;
        carved_walk(b, block, [&](std::size_t rank, std::size_t c, long k) {
            state.x[idx] = x_edge + cols.x[c];
            state.y[idx] = cols.y[c];
            state.z[idx] = z_start + static_cast<double>(k) * a;
            const bool surface = slider ? k == cols.k_lo[c] : k == cols.k_hi[c] - 1;
            tag(first_gid + rank, body, k, b.m_cg_kg, surface);
        });
    };
    place(cg.substrate, Body::substrate, 0, 0.0, 0.5 * a_sub);
    place(cg.slider, Body::slider, static_cast<std::uint64_t>(cg.substrate.count()), slider_x_edge,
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
    const long slider_top = cg.slider.cells[2] - 1;
    for (std::size_t i = 0; i < tags.body.size(); ++i) {
        if (!tags.owned[i]) continue;
        const auto id = static_cast<std::uint32_t>(i);
        if (!tags.is_slider(i)) {
            if (tags.surface[i]) tags.substrate_top.push_back(id);
            continue;
        }
        if (tags.surface[i]) tags.slider_bottom.push_back(id);
        if (tags.layer[i] == slider_top) tags.slider_top.push_back(id);
    }
}

}  // namespace tribosph::model
