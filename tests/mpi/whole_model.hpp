#pragma once

// The multi-rank tests compare a decomposed Simulation with a one-rank one: these assemble the
// owned values of every rank by global id, on every rank (tribosph itself never does).

#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "parallel/communicator.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::parallel {

/// The owned particles' values of `local` (a per-particle array of `tags`' rank) of every rank,
/// indexed by global id.
template <class T, class A>
std::vector<T, A> whole(const Communicator& comm, const particles::ParticleTags& tags,
                        const std::vector<T, A>& local) {
    std::vector<double> mine;  // global id, value
    for (std::size_t i = 0; i < local.size(); ++i) {
        if (!tags.owned[i]) continue;
        mine.push_back(tags.gid[i]);
        if constexpr (std::is_enum_v<T>)
            mine.push_back(static_cast<double>(static_cast<std::underlying_type_t<T>>(local[i])));
        else
            mine.push_back(static_cast<double>(local[i]));
    }
    const std::vector<double> all = comm.all_gather(mine);
    std::vector<T, A> out(all.size() / 2);
    for (std::size_t k = 0; k < all.size(); k += 2) {
        const auto g = static_cast<std::size_t>(all[k]);
        if constexpr (std::is_enum_v<T>)
            out[g] = static_cast<T>(static_cast<std::underlying_type_t<T>>(all[k + 1]));
        else
            out[g] = static_cast<T>(all[k + 1]);
    }
    return out;
}

/// The global ids of the particles a layer list of `tags` (local indices) names, over every
/// rank, ascending.
inline std::vector<std::uint32_t> whole_list(const Communicator& comm,
                                             const particles::ParticleTags& tags,
                                             const std::vector<std::uint32_t>& list) {
    std::vector<double> mine;
    for (const std::uint32_t i : list) mine.push_back(tags.gid[i]);
    const std::vector<double> all = comm.all_gather(mine);
    std::vector<std::uint32_t> out(all.begin(), all.end());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace tribosph::parallel
