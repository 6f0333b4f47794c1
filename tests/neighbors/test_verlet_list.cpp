// The half Verlet list of clusters: all particles grouped into clusters of up to 8 (one body, one
// block of 8 global ids, one ownership, consecutive indices), the owned clusters into slabs along
// x, and each owned particle's entries against brute force — each pair of particles within the
// list radius on exactly one list (or, in one cluster, the pair loop's own), ghosts on the lists
// of owned particles only — for one and for two bodies.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "cluster_list_check.hpp"
#include "neighbors/verlet_list.hpp"
#include "particles/particle_state.hpp"

namespace {

using namespace tribosph;

constexpr double a = 1e-6;

struct Particles {
    particles::ParticleState state;
    particles::ParticleTags tags;
};

/// A perturbed nx × ny × nz lattice of `body` appended to p, with global ids counting on.
void add_block(Particles& p, int nx, int ny, int nz, double z0, particles::Body body,
               std::mt19937_64& rng) {
    std::uniform_real_distribution<double> jitter(-0.1 * a, 0.1 * a);
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                p.state.x.push_back(i * a + jitter(rng));
                p.state.y.push_back(j * a + jitter(rng));
                p.state.z.push_back(z0 + k * a + jitter(rng));
                p.tags.gid.push_back(static_cast<std::uint32_t>(p.tags.gid.size()));
                p.tags.body.push_back(body);
            }
    const std::size_t n = p.tags.gid.size();
    const auto x = p.state.x, y = p.state.y, z = p.state.z;
    p.state.resize(n);  // zeroes every field
    p.state.x = x, p.state.y = y, p.state.z = z;
    p.tags.mass.assign(n, 1.0);
    p.tags.fixed.assign(n, 0);
}

/// Two bodies one lattice spacing apart; about one particle in five is a ghost.
Particles two_bodies_with_ghosts() {
    std::mt19937_64 rng(17);
    Particles p;
    add_block(p, 7, 5, 3, 0.0, particles::Body::substrate, rng);  // 105: not a multiple of 8
    add_block(p, 5, 5, 3, 3.0 * a, particles::Body::slider, rng);
    std::bernoulli_distribution ghost(0.2);
    p.tags.owned.resize(p.tags.gid.size());
    for (auto& o : p.tags.owned) o = ghost(rng) ? 0 : 1;
    return p;
}

TEST(VerletList, ClustersHoldEveryParticleOnceWithinOneBodyIdBlockAndOwnership) {
    const Particles p = two_bodies_with_ghosts();
    neighbors::VerletList list;
    list.build(p.state, p.tags, 2.0 * a, 0.2 * a, false);
    std::vector<int> seen(p.tags.gid.size(), 0);
    std::size_t full = 0, ghost_clusters = 0;
    for (std::size_t c = 0; c < list.cluster_count(); ++c) {
        const neighbors::Cluster cl = list.cluster(c);
        ASSERT_GE(cl.count, 1u);
        ASSERT_LE(cl.count, neighbors::Cluster::capacity);
        full += cl.full();
        ghost_clusters += !cl.owned;
        for (std::uint32_t i = cl.first; i < cl.first + cl.count; ++i) {
            ++seen[i];
            EXPECT_EQ(list.cluster_of(i), c);
            EXPECT_EQ(p.tags.owned[i] != 0, cl.owned) << i << " in cluster " << c;
            EXPECT_EQ(p.tags.body[i], p.tags.body[cl.first]);
            EXPECT_EQ(p.tags.gid[i] / 8, p.tags.gid[cl.first] / 8);
        }
    }
    for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], 1) << "particle " << i;
    EXPECT_GT(full, 0u);  // ghosts break some blocks, not all
    EXPECT_GT(ghost_clusters, 0u);
}

TEST(VerletList, SlabsHoldEveryOwnedClusterOnceInAscendingOrderAlongX) {
    // A bar long in x (its id blocks are rows of 8 along x), about one particle in five a ghost.
    std::mt19937_64 rng(23);
    Particles p;
    add_block(p, 48, 3, 2, 0.0, particles::Body::substrate, rng);
    std::bernoulli_distribution ghost(0.2);
    p.tags.owned.resize(p.tags.gid.size());
    for (auto& o : p.tags.owned) o = ghost(rng) ? 0 : 1;
    neighbors::VerletList list;
    list.build(p.state, p.tags, 1.5 * a, 0.2 * a, false);
    test::expect_each_pair_once(p.state, p.tags, list, 1.7 * a, false);
    std::vector<int> seen(list.cluster_count(), 0);
    double x_before = -1e300;
    ASSERT_GT(list.slab_count(), 1u);
    for (std::size_t slab = 0; slab < list.slab_count(); ++slab) {
        double x_lo = 1e300, x_hi = -1e300;
        for (auto c = list.slab_begin(slab); c != list.slab_end(slab); ++c) {
            if (c != list.slab_begin(slab)) EXPECT_LT(c[-1], c[0]);
            ++seen[*c];
            EXPECT_EQ(list.slab_of(*c), slab);
            const neighbors::Cluster cl = list.cluster(*c);
            double x = p.state.x[cl.first];
            for (std::uint32_t i = cl.first; i < cl.first + cl.count; ++i)
                x = std::min(x, p.state.x[i]);
            x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
        }
        if (list.slab_begin(slab) == list.slab_end(slab)) continue;
        EXPECT_GT(x_lo, x_before);  // slabs follow each other along x
        x_before = x_hi;
    }
    for (std::size_t c = 0; c < list.cluster_count(); ++c)
        EXPECT_EQ(seen[c], list.cluster(c).owned ? 1 : 0) << "cluster " << c;
}

TEST(VerletList, ThreadsTakeTheSlabsOfEachParityMostEntriesFirst) {
    // Two bodies of different lengths, the short one over the middle of the long one: the
    // slabs under it hold more entries than those before and after it.
    std::mt19937_64 rng(29);
    Particles p;
    add_block(p, 48, 4, 2, 0.0, particles::Body::substrate, rng);
    const std::size_t substrate = p.state.x.size();
    add_block(p, 16, 4, 2, 2.5 * a, particles::Body::slider, rng);
    for (std::size_t i = substrate; i < p.state.x.size(); ++i) p.state.x[i] += 16 * a;
    p.tags.owned.assign(p.tags.gid.size(), 1);
    neighbors::VerletList list;
    list.build(p.state, p.tags, 1.5 * a, 0.2 * a, true);
    const auto entries = [&](std::uint32_t slab) {
        std::size_t e = 0;
        for (auto c = list.slab_begin(slab); c != list.slab_end(slab); ++c) {
            const neighbors::Cluster cl = list.cluster(*c);
            for (std::uint32_t i = cl.first; i < cl.first + cl.count; ++i)
                e += (list.others_end(i) - list.pairs_begin(i)) +
                     (list.packed_end(i) - list.packed_begin(i));
        }
        return e;
    };
    ASSERT_GT(list.slab_count(), 4u);
    std::vector<int> seen(list.slab_count(), 0);
    bool uneven = false;
    for (std::size_t parity = 0; parity < 2; ++parity) {
        const auto& order = list.slabs_by_work(parity);
        for (std::size_t q = 0; q < order.size(); ++q) {
            EXPECT_EQ(order[q] % 2, parity);
            ++seen[order[q]];
            if (q == 0) continue;
            EXPECT_GE(entries(order[q - 1]), entries(order[q])) << "parity " << parity;
            uneven |= entries(order[q - 1]) > entries(order[q]);
        }
    }
    EXPECT_TRUE(uneven);  // the order is not the slabs' own
    for (std::size_t slab = 0; slab < list.slab_count(); ++slab) EXPECT_EQ(seen[slab], 1) << slab;
}

TEST(VerletList, HalfListsEqualBruteForceAndHoldEachPairOnceWithGhostsForOneAndTwoBodies) {
    const Particles p = two_bodies_with_ghosts();
    const double kappa_h = 2.0 * a, skin = 0.2 * a;
    for (const bool cross_body : {false, true}) {
        neighbors::VerletList list;
        list.build(p.state, p.tags, kappa_h, skin, cross_body);
        std::size_t entries = 0, pair_entries = 0, ghosts_listed = 0, partial_listed = 0;
        for (std::size_t i = 0; i < p.state.size(); ++i) {
            const test::ExpectedEntries got = test::listed_entries(list, i);
            if (!p.tags.owned[i]) {
                EXPECT_TRUE(got.pairs.empty() && got.others.empty()) << "ghost " << i;
                continue;
            }
            const test::ExpectedEntries want =
                test::brute_force_entries(p.state, p.tags, list, i, kappa_h + skin, cross_body);
            ASSERT_EQ(got.pairs, want.pairs) << "particle " << i << ", cross_body " << cross_body;
            ASSERT_EQ(got.others, want.others) << "particle " << i << ", cross_body " << cross_body;
            entries += got.pairs.size() + got.others.size();
            pair_entries += got.pairs.size();
            for (const std::uint32_t d : got.others)
                (list.cluster(d).owned ? partial_listed : ghosts_listed) += 1;
        }
        EXPECT_EQ(entries, list.total_entries());
        EXPECT_EQ(pair_entries, list.pair_entries());
        EXPECT_GT(pair_entries, 0u);
        EXPECT_GT(list.packed_entries(), 0u);
        EXPECT_GT(ghosts_listed, 0u);
        EXPECT_GT(partial_listed, 0u);
        test::expect_each_pair_once(p.state, p.tags, list, kappa_h + skin, cross_body);
    }
}

}  // namespace
