// The choice of each body's grid over the ranks (parallel/grid_choice, parallel/grid_cuts): the
// ghost estimate against hand counts, what each parallel.decomposition mode allows, and that
// N_l = 100 (432 million particles) gives every one of 4096 ranks a block of both bodies.
#include <gtest/gtest.h>

#include <string>

#include "model/cg_model.hpp"
#include "parallel/grid_choice.hpp"
#include "parallel/grid_cuts.hpp"

namespace tribosph::parallel {
namespace {

using particles::Body;

model::CgModel reference(long n_l) {
    model::ModelParams p;  // the reference geometry: 3 x 1 x 1 substrate, 1 x 1 x 1/2 slider
    p.n_l = n_l;
    config::Config c;
    c.model = p;
    return model::build_cg_model(c);
}

/// The list radius at t = 0 (κ h0 + the default skin of 0.05 h0).
double list_radius(const model::CgModel& cg) {
    return 3.05 * cg.h0_max_m;
}

TEST(GridChoice, GhostEstimateCountsTheHaloPlanes) {
    // 16k reference (substrate 60 x 20 x 10, slider 20 x 20 x 10), 3 planes of halo.
    const model::CgModel cg = reference(3000);
    // x slabs on 3 ranks: 3 + 6 + 3 planes of 20 x 10 particles (the 4 800 ghosts measured).
    EXPECT_EQ(estimated_ghosts(cg.substrate, {3, 1}, 3, {}), 12 * 200);
    EXPECT_EQ(estimated_ghosts(cg.slider, {3, 1}, 3, {}), 12 * 200);
    // 2 x 2 of the substrate: each block 30 x 10 columns with 3 planes across each cut face:
    // (33 · 13 − 30 · 10) · 10 per block.
    EXPECT_EQ(estimated_ghosts(cg.substrate, {2, 2}, 3, {}), 4 * (33 * 13 - 300) * 10);
    // A periodic y: no y ghosts without a y cut, both faces of each block with one.
    EXPECT_EQ(estimated_ghosts(cg.substrate, {3, 1}, 3, {.y = true}), 12 * 200);
    EXPECT_EQ(estimated_ghosts(cg.substrate, {1, 2}, 3, {.y = true}), 2 * 6 * 60 * 10);
    EXPECT_EQ(estimated_ghosts(cg.substrate, {1, 2}, 3, {}), 2 * 3 * 60 * 10);
    EXPECT_EQ(estimated_ghosts(cg.substrate, {1, 1}, 3, {.y = true}), 0);
    // A periodic track in x: every x slab has both faces (3 slabs: 3 · 6 planes), none uncut.
    EXPECT_EQ(estimated_ghosts(cg.substrate, {3, 1}, 3, {.x = true}), 18 * 200);
    EXPECT_EQ(estimated_ghosts(cg.substrate, {1, 1}, 3, {.x = true}), 0);
    // Two slabs of 30 planes: 3 + 30 + 3 with the wrap, 30 + 3 without.
    EXPECT_EQ(largest_block_with_halo(cg.substrate, {2, 1}, 3, {.x = true}), 36 * 200);
    EXPECT_EQ(largest_block_with_halo(cg.substrate, {2, 1}, 3, {}), 33 * 200);
    // The finite slider (20 of the track's 60 cells) is not periodic; one as long as it is.
    const PeriodicAxes track{.x = true};
    EXPECT_TRUE(body_periodicity(cg, Body::substrate, track).x);
    EXPECT_FALSE(body_periodicity(cg, Body::slider, track).x);
    EXPECT_FALSE(body_periodicity(cg, Body::substrate, {}).x);
}

TEST(GridChoice, ModesAllowTheirShapesAndAutoIsTheBest) {
    const model::CgModel cg = reference(3000);
    const double r = list_radius(cg);
    const long halo = 3;
    for (const int ranks : {1, 2, 3, 4, 6, 8, 12, 16}) {
        const auto slabs = choose_grid(cg, ranks, r, "slabs_x", {});
        const auto grid = choose_grid(cg, ranks, r, "grid_xy", {});
        const auto best = choose_grid(cg, ranks, r, "auto", {});
        const model::BodyModel* lattices[2] = {&cg.substrate, &cg.slider};
        for (std::size_t b = 0; b < 2; ++b) {
            EXPECT_EQ(slabs[b].px * slabs[b].py, ranks);
            EXPECT_EQ(grid[b].px * grid[b].py, ranks);
            EXPECT_EQ(best[b].px * best[b].py, ranks);
            EXPECT_EQ(slabs[b].py, 1);
            if (ranks > 1) EXPECT_GE(grid[b].py, 2);
            const long g = estimated_ghosts(*lattices[b], best[b], halo, {});
            EXPECT_LE(g, estimated_ghosts(*lattices[b], slabs[b], halo, {})) << ranks;
            EXPECT_LE(g, estimated_ghosts(*lattices[b], grid[b], halo, {})) << ranks;
        }
    }
    // 16 ranks: 60 / 16 < 4 planes per substrate slab, 20 / 16 for the slider: a grid wins.
    const auto best = choose_grid(cg, 16, r, "auto", {});
    EXPECT_GT(best[0].py, 1);
    EXPECT_GT(best[1].py, 1);
}

TEST(GridChoice, NL100GivesEveryOneOf4096RanksItsBlocks) {
    // 1800 x 600 x 300 substrate, 600 x 600 x 300 slider: slabs would leave 2296 ranks without
    // any slider particle and every slab thinner than its halo.
    const model::CgModel cg = reference(100);
    ASSERT_EQ(cg.substrate.cells[0], 1800);
    ASSERT_EQ(cg.slider.cells[0], 600);
    const int ranks = 4096;
    const auto shape = choose_grid(cg, ranks, list_radius(cg), "auto", {});
    const GridCuts cuts(cg, shape);
    std::size_t smallest = cg.n_cg, largest = 0;
    for (int rank = 0; rank < ranks; ++rank) {
        const model::LatticePart part = cuts.home(rank);
        ASSERT_FALSE(part.block[0].empty()) << rank;
        ASSERT_FALSE(part.block[1].empty()) << rank;
        smallest = std::min(smallest, part.count(cg));
        largest = std::max(largest, part.count(cg));
    }
    // Balanced to within a plane along x and y of each body.
    EXPECT_LT(static_cast<double>(largest), 1.3 * static_cast<double>(smallest));
    // Fewer ghosts than owned particles in all: a block is wider than its halo.
    const long ghosts = estimated_ghosts(cg.substrate, shape[0], 3, {}) +
                        estimated_ghosts(cg.slider, shape[1], 3, {});
    EXPECT_LT(ghosts, 2 * cg.n_cg);
}

TEST(GridCuts, OwnersAtTheLatticeAreTheHomeBlocks) {
    const model::CgModel cg = reference(3000);
    const GridCuts cuts(cg, {GridShape{3, 2}, GridShape{2, 3}});
    const double a = cg.a_cg_m;
    for (int rank = 0; rank < 6; ++rank) {
        const model::LatticePart part = cuts.home(rank);
        for (std::size_t b = 0; b < 2; ++b) {
            const auto& lat = b == 0 ? cg.substrate : cg.slider;
            const auto& block = part.block[b];
            for (long i = block.i_lo; i < block.i_hi; ++i)
                for (long j = block.j_lo; j < block.j_hi; ++j) {
                    // Column (i, j) relative to the body's mean position.
                    const double x = (static_cast<double>(i) - 0.5 * (lat.cells[0] - 1)) * a;
                    const double y = (static_cast<double>(j) - 0.5 * (lat.cells[1] - 1)) * a;
                    ASSERT_EQ(cuts.owner(static_cast<Body>(b), x, y), rank) << i << " " << j;
                }
        }
    }
}

}  // namespace
}  // namespace tribosph::parallel
