// The cluster Verlet list: owned particles grouped into clusters of up to 8 (one body, one block
// of 8 global ids, consecutive indices), and each cluster's list against brute force, with
// ghosts in the lists but not in clusters, for one and for two bodies.
#include <gtest/gtest.h>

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
    p.state.resize(n);  // keeps x, y, z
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

TEST(VerletList, ClustersHoldEveryOwnedParticleOnceWithinOneBodyAndIdBlock) {
    const Particles p = two_bodies_with_ghosts();
    neighbors::VerletList list;
    list.build(p.state, p.tags, 2.0 * a, 0.2 * a, false);
    std::vector<int> seen(p.tags.gid.size(), 0);
    std::size_t full = 0;
    for (std::size_t c = 0; c < list.cluster_count(); ++c) {
        const neighbors::Cluster cl = list.cluster(c);
        ASSERT_GE(cl.count, 1u);
        ASSERT_LE(cl.count, neighbors::Cluster::capacity);
        full += cl.count == neighbors::Cluster::capacity;
        for (std::uint32_t i = cl.first; i < cl.first + cl.count; ++i) {
            ++seen[i];
            EXPECT_TRUE(p.tags.owned[i]) << "ghost " << i << " in cluster " << c;
            EXPECT_EQ(p.tags.body[i], p.tags.body[cl.first]);
            EXPECT_EQ(p.tags.gid[i] / 8, p.tags.gid[cl.first] / 8);
        }
    }
    for (std::size_t i = 0; i < seen.size(); ++i)
        EXPECT_EQ(seen[i], p.tags.owned[i] ? 1 : 0) << "particle " << i;
    EXPECT_GT(full, 0u);  // ghosts break some blocks, not all
}

TEST(VerletList, ClusterListsEqualBruteForceWithGhostsForOneAndTwoBodies) {
    const Particles p = two_bodies_with_ghosts();
    const double kappa_h = 2.0 * a, skin = 0.2 * a;
    for (const bool cross_body : {false, true}) {
        neighbors::VerletList list;
        list.build(p.state, p.tags, kappa_h, skin, cross_body);
        std::size_t entries = 0, ghosts_listed = 0;
        for (std::size_t c = 0; c < list.cluster_count(); ++c) {
            const auto expected = test::brute_force_cluster_list(p.state, p.tags, list.cluster(c),
                                                                 kappa_h + skin, cross_body);
            const std::vector<std::uint32_t> got(list.begin(c), list.end(c));
            ASSERT_EQ(got, expected) << "cluster " << c << ", cross_body " << cross_body;
            entries += got.size();
            for (const std::uint32_t j : got) ghosts_listed += p.tags.owned[j] ? 0 : 1;
        }
        EXPECT_EQ(entries, list.total_entries());
        EXPECT_GT(ghosts_listed, 0u);
    }
}

}  // namespace
