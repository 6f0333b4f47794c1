// The lattice built in parts (model::build_lattice with a LatticePart): the same global ids,
// Morton order and tags as the whole lattice, whatever block of cells is built.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "model/lattice_builder.hpp"

namespace tribosph::model {
namespace {

/// Odd lattice sizes (no power of two), so that the Morton curve leaves the lattice often.
CgModel odd_model() {
    CgModel cg;
    cg.a_cg_m = 1.0;
    for (BodyModel* b : {&cg.substrate, &cg.slider}) b->a_cg_m = 1.0, b->m_cg_kg = 2.0;
    cg.substrate.cells = {13, 6, 5};
    cg.slider.cells = {7, 6, 3};
    cg.n_cg = cg.substrate.count() + cg.slider.count();
    return cg;
}

/// The reference order: every cell's Morton key (x bits at 3l, y at 3l+1, z at 3l+2), sorted.
std::vector<std::array<long, 3>> morton_sorted(const BodyModel& lat) {
    auto key = [](const std::array<long, 3>& c) {
        std::uint64_t k = 0;
        for (int bit = 0; bit < 21; ++bit)
            for (int axis = 0; axis < 3; ++axis)
                k |= ((static_cast<std::uint64_t>(c[axis]) >> bit) & 1u) << (3 * bit + axis);
        return k;
    };
    std::vector<std::array<long, 3>> cells;
    for (long k = 0; k < lat.cells[2]; ++k)
        for (long j = 0; j < lat.cells[1]; ++j)
            for (long i = 0; i < lat.cells[0]; ++i) cells.push_back({i, j, k});
    std::sort(cells.begin(), cells.end(),
              [&](const auto& a, const auto& b) { return key(a) < key(b); });
    return cells;
}

TEST(LatticeBuilder, WholeLatticeIsInMortonOrderOfEachBody) {
    const CgModel cg = odd_model();
    ModelParams params;
    params.gap_a_cg = 1.0;
    particles::ParticleState s;
    particles::ParticleTags t;
    build_lattice(cg, params, LatticePart::whole(cg), s, t);
    ASSERT_EQ(s.size(), static_cast<std::size_t>(cg.n_cg));
    std::size_t g = 0;
    for (const BodyModel* lat : {&cg.substrate, &cg.slider}) {
        const bool slider = lat == &cg.slider;
        const double z0 = slider ? cg.substrate.cells[2] + 0.5 : 0.5;
        for (const auto& [i, j, k] : morton_sorted(*lat)) {
            ASSERT_EQ(t.gid[g], g);
            EXPECT_EQ(t.is_slider(g), slider);
            EXPECT_EQ(s.x[g], 0.5 + static_cast<double>(i)) << g;
            EXPECT_EQ(s.y[g], 0.5 + static_cast<double>(j)) << g;
            EXPECT_EQ(s.z[g], z0 + static_cast<double>(k)) << g;
            EXPECT_EQ(t.layer[g], k);
            ++g;
        }
    }
}

TEST(LatticeBuilder, EveryPartHoldsTheWholeLatticesParticlesOfItsBlocks) {
    const CgModel cg = odd_model();
    ModelParams params;
    params.fixed_substrate_layers = 2;
    params.slider_x_offset_um = 3.0;
    particles::ParticleState ws, s;
    particles::ParticleTags wt, t;
    build_lattice(cg, params, LatticePart::whole(cg), ws, wt);
    // Blocks of a 3 x 2 grid of each body (one of them empty along x for the slider's 7
    // columns cut 4 ways), built one by one: together every particle exactly once.
    std::vector<int> times_built(ws.size(), 0);
    const long cuts_x[2][5] = {{0, 3, 7, 10, 13}, {0, 0, 2, 5, 7}};
    const long cuts_y[3] = {0, 4, 6};
    for (int px = 0; px < 4; ++px)
        for (int py = 0; py < 2; ++py) {
            LatticePart part;
            for (std::size_t b = 0; b < 2; ++b)
                part.block[b] = {cuts_x[b][px], cuts_x[b][px + 1], cuts_y[py], cuts_y[py + 1]};
            build_lattice(cg, params, part, s, t);
            ASSERT_EQ(s.size(), part.count(cg));
            ASSERT_TRUE(std::is_sorted(t.gid.begin(), t.gid.end()));
            for (std::size_t n = 0; n < s.size(); ++n) {
                const std::uint32_t g = t.gid[n];
                ASSERT_LT(g, ws.size());
                ++times_built[g];
                EXPECT_EQ(s.x[n], ws.x[g]);
                EXPECT_EQ(s.y[n], ws.y[g]);
                EXPECT_EQ(s.z[n], ws.z[g]);
                EXPECT_EQ(t.x0[n], wt.x0[g]);
                EXPECT_EQ(t.body[n], wt.body[g]);
                EXPECT_EQ(t.layer[n], wt.layer[g]);
                EXPECT_EQ(t.fixed[n], wt.fixed[g]);
                EXPECT_EQ(t.mass[n], wt.mass[g]);
                EXPECT_TRUE(t.owned[n]);
                const auto& block = part.block[static_cast<std::size_t>(t.body[n])];
                const long i = std::lround(s.x[n] - 0.5 - (t.is_slider(n) ? 3e-6 : 0.0));
                EXPECT_GE(i, block.i_lo);
                EXPECT_LT(i, block.i_hi);
            }
        }
    for (std::size_t g = 0; g < times_built.size(); ++g) EXPECT_EQ(times_built[g], 1) << g;
}

}  // namespace
}  // namespace tribosph::model
