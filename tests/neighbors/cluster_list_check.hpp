#pragma once

#include <cstdint>
#include <vector>

#include "neighbors/verlet_list.hpp"
#include "particles/particle_state.hpp"
#include "particles/periodic_y.hpp"

namespace tribosph::test {

/// By brute force: every particle (owned or ghost) of the members' body, or of any body with
/// `cross_body`, closer than `radius` to a member of `cl` (the members themselves included),
/// in ascending index — what VerletList::build must list for that cluster.
inline std::vector<std::uint32_t> brute_force_cluster_list(const particles::ParticleState& s,
                                                           const particles::ParticleTags& t,
                                                           const neighbors::Cluster& cl,
                                                           double radius, bool cross_body,
                                                           particles::PeriodicY periodic = {}) {
    std::vector<std::uint32_t> out;
    for (std::size_t j = 0; j < s.size(); ++j) {
        if (!cross_body && t.body[j] != t.body[cl.first]) continue;
        for (std::size_t i = cl.first; i < cl.first + cl.count; ++i) {
            const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j];
            const double dy = periodic.separation(s.y[i] - s.y[j]);
            if (dx * dx + dy * dy + dz * dz < radius * radius) {
                out.push_back(static_cast<std::uint32_t>(j));
                break;
            }
        }
    }
    return out;
}

}  // namespace tribosph::test
