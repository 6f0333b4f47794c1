#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "neighbors/verlet_list.hpp"
#include "particles/particle_state.hpp"
#include "particles/periodic_box.hpp"

namespace tribosph::test {

/// What VerletList::build must list for one owned particle.
struct ExpectedEntries {
    std::vector<std::uint32_t> pairs, others;
};

/// True when particles i and j are closer than `radius` and may interact (same body, or any
/// with `cross_body`).
inline bool within(const particles::ParticleState& s, const particles::ParticleTags& t,
                   std::size_t i, std::size_t j, double radius, bool cross_body,
                   particles::PeriodicBox periodic) {
    if (!cross_body && t.body[j] != t.body[i]) return false;
    const double dx = periodic.dx(s.x[i] - s.x[j]), dy = periodic.dy(s.y[i] - s.y[j]);
    const double dz = s.z[i] - s.z[j];
    return dx * dx + dy * dy + dz * dz < radius * radius;
}

/// By brute force, from the list's clusters and slabs: the clusters D other than i's own, C,
/// with a member within `radius` of i, in ascending index — as pair entries the owned full ones
/// after C in (slab, index), as other entries the owned partial ones after C and the ghost ones.
inline ExpectedEntries brute_force_entries(const particles::ParticleState& s,
                                           const particles::ParticleTags& t,
                                           const neighbors::VerletList& list, std::size_t i,
                                           double radius, bool cross_body,
                                           particles::PeriodicBox periodic = {}) {
    ExpectedEntries out;
    const std::uint32_t c = list.cluster_of(i);
    for (std::uint32_t d = 0; d < list.cluster_count(); ++d) {
        if (d == c) continue;
        const neighbors::Cluster D = list.cluster(d);
        bool near = false;
        for (std::uint32_t j = D.first; j < D.first + D.count; ++j)
            near = near || within(s, t, i, j, radius, cross_body, periodic);
        if (!near) continue;
        // (slab, index) order; the first slab follows the last when the slabs wrap.
        const std::uint32_t sc = list.slab_of(c), sd = list.slab_of(d);
        const bool after = sc == sd                   ? c < d
                           : sd == list.next_slab(sc) ? true
                           : sc == list.next_slab(sd) ? false
                                                      : sc < sd;
        if (!D.owned)
            out.others.push_back(d);
        else if (after)
            (D.full() ? out.pairs : out.others).push_back(d);
    }
    return out;
}

/// The list's entries of owned particle i, the clusters of its packed entries among the pair
/// entries (in ascending index).
inline ExpectedEntries listed_entries(const neighbors::VerletList& list, std::size_t i) {
    ExpectedEntries out{{list.pairs_begin(i), list.pairs_end(i)},
                        {list.others_begin(i), list.others_end(i)}};
    for (auto e = list.packed_begin(i); e != list.packed_end(i); ++e)
        out.pairs.push_back(e->first), out.pairs.push_back(e->second);
    std::sort(out.pairs.begin(), out.pairs.end());
    return out;
}

/// How many times particle i's list computes member `lane` of cluster d: once for each entry of
/// d, a packed entry only where that lane takes d.
inline int times_listed(const neighbors::VerletList& list, std::size_t i, std::uint32_t d,
                        std::uint32_t lane) {
    int found = 0;
    for (auto e = list.pairs_begin(i); e != list.pairs_end(i); ++e) found += *e == d;
    for (auto e = list.others_begin(i); e != list.others_end(i); ++e) found += *e == d;
    for (auto e = list.packed_begin(i); e != list.packed_end(i); ++e) {
        const bool from_first = (e->first_lanes >> lane & 1u) != 0;
        found += from_first ? e->first == d : e->second == d;
    }
    return found;
}

/// Every ordered pair (i, j) within `radius`, i owned, is computed exactly once from i's side:
/// j in i's own cluster (the pair loop's own), or j's cluster on i's list (of a packed entry,
/// in the lane that takes it), or, for an owned j, i's cluster on j's list — never both. Pair
/// entries lie in i's slab or the next one; a packed entry's clusters are full, distinct, and
/// each takes lanes.
inline void expect_each_pair_once(const particles::ParticleState& s,
                                  const particles::ParticleTags& t,
                                  const neighbors::VerletList& list, double radius, bool cross_body,
                                  particles::PeriodicBox periodic = {}) {
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!t.owned[i]) continue;
        const std::uint32_t c = list.cluster_of(i);
        for (auto e = list.pairs_begin(i); e != list.pairs_end(i); ++e)
            EXPECT_TRUE(list.slab_of(*e) == list.slab_of(c) ||
                        list.slab_of(*e) == list.next_slab(list.slab_of(c)))
                << i;
        for (auto e = list.packed_begin(i); e != list.packed_end(i); ++e) {
            EXPECT_NE(e->first, e->second) << i;
            EXPECT_TRUE(list.cluster(e->first).full() && list.cluster(e->second).full()) << i;
            EXPECT_TRUE(e->first_lanes != 0 && e->first_lanes < 255u) << i;
        }
        for (std::size_t j = 0; j < s.size(); ++j) {
            if (j == i || !within(s, t, i, j, radius, cross_body, periodic)) continue;
            const std::uint32_t d = list.cluster_of(j);
            const auto lane_j = static_cast<std::uint32_t>(j - list.cluster(d).first);
            const auto lane_i = static_cast<std::uint32_t>(i - list.cluster(c).first);
            const int from_i = d == c ? 1 : times_listed(list, i, d, lane_j);
            const int from_j = d == c || !t.owned[j] ? 0 : times_listed(list, j, c, lane_i);
            if (t.owned[j])
                EXPECT_EQ(from_i + from_j, 1) << "pair " << i << ", " << j;
            else
                EXPECT_EQ(from_i, 1) << "pair " << i << " with ghost " << j;
            ++pairs;
        }
    }
    EXPECT_GT(pairs, 0u);
}

/// Every owned particle's list equals brute_force_entries, and every pair within `radius` is
/// computed once (expect_each_pair_once).
inline void expect_list_is_brute_force(const particles::ParticleState& s,
                                       const particles::ParticleTags& t,
                                       const neighbors::VerletList& list, double radius,
                                       bool cross_body, particles::PeriodicBox periodic = {}) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!t.owned[i]) continue;
        const ExpectedEntries want =
            brute_force_entries(s, t, list, i, radius, cross_body, periodic);
        const ExpectedEntries got = listed_entries(list, i);
        ASSERT_EQ(got.pairs, want.pairs) << "particle " << i;
        ASSERT_EQ(got.others, want.others) << "particle " << i;
    }
    expect_each_pair_once(s, t, list, radius, cross_body, periodic);
}

}  // namespace tribosph::test
