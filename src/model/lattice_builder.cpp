#include "model/lattice_builder.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace tribosph::model {
namespace {

/// Spreads the low 21 bits of v so that two zero bits separate each (for a 3D Morton key).
std::uint64_t spread_bits(std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
}

/// The cells of a lattice in Morton (Z-curve) order: lattice neighbours, which are the SPH
/// neighbours, then lie close together in memory.
std::vector<std::array<long, 3>> cells_in_morton_order(const BodyLattice& lat) {
    std::vector<std::pair<std::uint64_t, std::array<long, 3>>> keyed;
    keyed.reserve(static_cast<std::size_t>(lat.count()));
    for (long k = 0; k < lat.cells[2]; ++k)
        for (long j = 0; j < lat.cells[1]; ++j)
            for (long i = 0; i < lat.cells[0]; ++i) {
                const auto key = spread_bits(static_cast<std::uint64_t>(i)) |
                                 spread_bits(static_cast<std::uint64_t>(j)) << 1 |
                                 spread_bits(static_cast<std::uint64_t>(k)) << 2;
                keyed.push_back({key, {i, j, k}});
            }
    std::sort(keyed.begin(), keyed.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::array<long, 3>> cells;
    cells.reserve(keyed.size());
    for (const auto& kc : keyed) cells.push_back(kc.second);
    return cells;
}

}  // namespace

void build_lattice(const CgModel& cg, const ModelParams& params, particles::ParticleState& state,
                   particles::ParticleTags& tags) {
    using particles::Body;
    const std::size_t n = static_cast<std::size_t>(cg.n_cg);
    state.resize(n);
    tags = particles::ParticleTags{};
    tags.mass.assign(n, cg.m_cg_kg);
    tags.body.resize(n);
    tags.layer.resize(n);
    tags.fixed.assign(n, 0);
    const double a = cg.a_cg_m;
    const double slider_z0 =
        (static_cast<double>(cg.substrate.cells[2]) - 0.5 + params.gap_a_cg) * a;
    const double slider_x0 = params.slider_x_offset_um * 1e-6 + 0.5 * a;

    std::size_t idx = 0;
    auto place = [&](const BodyLattice& lat, Body body, double x_start, double z_start) {
        for (const auto& [i, j, k] : cells_in_morton_order(lat)) {
            state.x[idx] = x_start + static_cast<double>(i) * a;
            state.y[idx] = (static_cast<double>(j) + 0.5) * a;
            state.z[idx] = z_start + static_cast<double>(k) * a;
            tags.body[idx] = body;
            tags.layer[idx] = static_cast<std::int32_t>(k);
            if (body == Body::substrate && k < params.fixed_substrate_layers) tags.fixed[idx] = 1;
            ++idx;
        }
    };
    place(cg.substrate, Body::substrate, 0.5 * a, 0.5 * a);
    place(cg.slider, Body::slider, slider_x0, slider_z0);
    tags.x0 = state.x;
    tags.y0 = state.y;
    tags.z0 = state.z;
    tags.own_all();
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
