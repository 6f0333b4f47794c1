#include "neighbors/verlet_list.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "particles/parallel_threshold.hpp"

namespace tribosph::neighbors {

void VerletList::group_into_clusters(const particles::ParticleTags& tags) {
    clusters_.clear();
    const std::size_t n = tags.owned.size();
    cluster_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto index = static_cast<std::uint32_t>(i);
        if (!clusters_.empty()) {
            Cluster& last = clusters_.back();
            const std::uint32_t first = last.first;
            if (last.count < Cluster::capacity && tags.body[first] == tags.body[i] &&
                last.owned == (tags.owned[i] != 0) &&
                tags.gid[first] / Cluster::capacity == tags.gid[i] / Cluster::capacity) {
                ++last.count;
                cluster_of_[i] = static_cast<std::uint32_t>(clusters_.size() - 1);
                continue;
            }
        }
        cluster_of_[i] = static_cast<std::uint32_t>(clusters_.size());
        clusters_.push_back({index, 1, tags.owned[i] != 0});
    }
}

void VerletList::sort_into_slabs(const particles::ParticleState& s, double radius,
                                 particles::PeriodicBox periodic) {
    // A cluster's place along x is its members' smallest x (in the box when x is periodic; its
    // members, unwrapped, lie together). Two clusters with members closer than r_list are closer
    // than r_list + the larger extent, so that with slabs this wide (and a margin for the
    // rounding of the division) they lie in the same or adjacent slabs — along a periodic x the
    // last slab and the first are adjacent too.
    const std::size_t clusters = clusters_.size();
    std::vector<double> at(clusters, 0.0);
    double lo = 0, hi = 0, extent = 0;
    bool any = false;
    for (std::size_t c = 0; c < clusters; ++c) {
        const Cluster cl = clusters_[c];
        if (!cl.owned) continue;
        double x0 = s.x[cl.first], x1 = x0;
        for (std::uint32_t i = cl.first + 1; i < cl.first + cl.count; ++i)
            x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
        at[c] = periodic.in_box(0, x0);
        extent = std::max(extent, x1 - x0);
        lo = any ? std::min(lo, at[c]) : at[c], hi = any ? std::max(hi, at[c]) : at[c];
        any = true;
    }
    double width = (radius + extent) * (1.0 + 1e-9);
    std::size_t slabs = any ? static_cast<std::size_t>((hi - lo) / width) + 1 : 0;
    wrapped_slabs_ = false;
    if (periodic.enabled(0) && any) {
        // Slabs tiling [0, L_x): an even number of them from 4 on, so that the last (odd) and the
        // first (even) slab, adjacent across the boundary, are never computed at once; with
        // fewer, the pairs across the boundary lie between slabs 0 and 1, or within slab 0.
        lo = 0.0;
        slabs = static_cast<std::size_t>(periodic.length[0] / width);
        slabs = slabs >= 4 ? slabs - slabs % 2 : std::clamp<std::size_t>(slabs, 1, 2);
        width = periodic.length[0] / static_cast<double>(slabs);
        wrapped_slabs_ = slabs >= 4;
    }
    const auto slab = [&](double x) {
        return std::min(static_cast<std::uint32_t>((x - lo) / width),
                        static_cast<std::uint32_t>(slabs - 1));
    };
    slab_of_.assign(clusters, 0);
    slab_start_.assign(slabs + 1, 0);
    for (std::size_t c = 0; c < clusters; ++c)
        if (clusters_[c].owned) ++slab_start_[(slab_of_[c] = slab(at[c])) + 1];
    for (std::size_t k = 0; k < slabs; ++k) slab_start_[k + 1] += slab_start_[k];
    slab_order_.resize(slab_start_[slabs]);
    std::vector<std::size_t> next(slab_start_.begin(), slab_start_.end() - 1);
    for (std::size_t c = 0; c < clusters; ++c)
        if (clusters_[c].owned) slab_order_[next[slab_of_[c]]++] = static_cast<std::uint32_t>(c);
}

void VerletList::order_slabs_by_entries() {
    std::vector<std::size_t> entries(slab_count(), 0);
    for (std::size_t slab = 0; slab < slab_count(); ++slab)
        for (const std::uint32_t* c = slab_begin(slab); c != slab_end(slab); ++c) {
            const Cluster cl = clusters_[*c];
            entries[slab] += offsets_[2 * (cl.first + cl.count)] - offsets_[2 * cl.first] +
                             packed_offsets_[cl.first + cl.count] - packed_offsets_[cl.first];
        }
    for (std::size_t parity = 0; parity < 2; ++parity) {
        std::vector<std::uint32_t>& order = slabs_by_work_[parity];
        order.clear();
        for (std::size_t slab = parity; slab < slab_count(); slab += 2)
            order.push_back(static_cast<std::uint32_t>(slab));
        std::stable_sort(order.begin(), order.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return entries[a] > entries[b]; });
    }
}

void VerletList::build(const particles::ParticleState& s, const particles::ParticleTags& tags,
                       double kappa_h_max, double skin, bool cross_body,
                       particles::PeriodicBox periodic) {
    const std::size_t n = s.size();
    const double radius = kappa_h_max + skin;
    const double r2_list = radius * radius;
    std::vector<std::uint32_t> all(n);
    std::iota(all.begin(), all.end(), 0u);
    grid_.build(s.x, s.y, s.z, all, radius, periodic);
    group_into_clusters(tags);
    sort_into_slabs(s, radius, periodic);
    const std::size_t clusters = clusters_.size();
    // (slab, index): the order in which a pair of owned clusters is on the earlier one's list;
    // with wrapped slabs, a pair of the last slab and the first is on the last one's list (the
    // first slab follows the last).
    const auto before = [&](std::size_t c, std::size_t d) {
        const std::uint32_t sc = slab_of_[c], sd = slab_of_[d];
        if (sc == sd) return c < d;
        if (sd == next_slab(sc)) return true;
        if (sc == next_slab(sd)) return false;
        return sc < sd;
    };

    // The clusters with a member within r_list of a member of owned cluster c, ascending, each
    // with the mask of c's members (bit l: member l) it is within r_list of, and which of its
    // own members are within r_list of which of c's (bit 8 l + k: its member k of c's member l).
    // The cells around the members (each cell once), every particle in them tested against all
    // members.
    struct Near {
        std::uint32_t cluster;
        std::uint32_t members;
        std::uint64_t lanes;
    };
    auto collect = [&](std::size_t c, std::vector<std::size_t>& cells, std::vector<Near>& near) {
        cells.clear();
        near.clear();
        const Cluster cl = clusters_[c];
        double mx[Cluster::capacity], my[Cluster::capacity], mz[Cluster::capacity];
        for (std::uint32_t l = 0; l < Cluster::capacity; ++l) {
            const std::uint32_t i = cl.first + (l < cl.count ? l : 0);
            mx[l] = s.x[i], my[l] = s.y[i], mz[l] = s.z[i];
            if (l < cl.count)
                grid_.for_each_stencil_cell(s.x[i], s.y[i], s.z[i],
                                            [&](std::size_t cell) { cells.push_back(cell); });
        }
        std::sort(cells.begin(), cells.end());
        cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
        // The members' bounding box grown by r_list: a cheap first test (x and y as minimum
        // images about the box centre, the members being within r_list of each other).
        double lo[3] = {mx[0], my[0], mz[0]}, hi[3] = {mx[0], my[0], mz[0]};
        for (std::uint32_t l = 1; l < cl.count; ++l) {
            const double x = mx[0] + periodic.dx(mx[l] - mx[0]);
            const double y = my[0] + periodic.dy(my[l] - my[0]);
            lo[0] = std::min(lo[0], x), hi[0] = std::max(hi[0], x);
            lo[1] = std::min(lo[1], y), hi[1] = std::max(hi[1], y);
            lo[2] = std::min(lo[2], mz[l]), hi[2] = std::max(hi[2], mz[l]);
        }
        double centre[3], reach[3];
        for (int k = 0; k < 3; ++k)
            centre[k] = 0.5 * (lo[k] + hi[k]), reach[k] = 0.5 * (hi[k] - lo[k]) + radius;
        const auto body = tags.body[cl.first];
        for (const std::size_t cell : cells)
            for (const std::uint32_t* p = grid_.cell_begin(cell); p != grid_.cell_end(cell); ++p) {
                const std::uint32_t j = *p;
                if (!cross_body && tags.body[j] != body) continue;
                const double xj = s.x[j], yj = s.y[j], zj = s.z[j];
                if (std::abs(periodic.dx(xj - centre[0])) > reach[0] ||
                    std::abs(zj - centre[2]) > reach[2] ||
                    std::abs(periodic.dy(yj - centre[1])) > reach[1])
                    continue;
                std::uint32_t members = 0;
                for (std::uint32_t l = 0; l < cl.count; ++l) {
                    const double dx = periodic.dx(mx[l] - xj), dz = mz[l] - zj;
                    const double dy = periodic.dy(my[l] - yj);
                    members |= static_cast<std::uint32_t>(dx * dx + dy * dy + dz * dz < r2_list)
                               << l;
                }
                if (members == 0) continue;
                const std::uint32_t d = cluster_of_[j], k = j - clusters_[d].first;
                std::uint64_t lanes = 0;
                for (std::uint32_t l = 0; l < cl.count; ++l)
                    lanes |= static_cast<std::uint64_t>(members >> l & 1u)
                             << (Cluster::capacity * l + k);
                near.push_back({d, members, lanes});
            }
        std::sort(near.begin(), near.end(),
                  [](const Near& a, const Near& b) { return a.cluster < b.cluster; });
        std::size_t kept = 0;
        for (std::size_t k = 0; k < near.size(); ++k) {
            if (kept > 0 && near[kept - 1].cluster == near[k].cluster)
                near[kept - 1].members |= near[k].members, near[kept - 1].lanes |= near[k].lanes;
            else
                near[kept++] = near[k];
        }
        near.resize(kept);
    };
    // Calls pair(l, cluster), packed(l, PackedPair) and other(l, cluster) for the entries of
    // member l of cluster c. The pair entries with members beyond r_list of l (`partial`) are
    // paired off, those with the most members within it first, each with the first one after
    // it in that order whose members within r_list lie in the other lanes; the singles in
    // ascending index, then the packed ones by first cluster.
    struct Partial {
        std::uint32_t cluster, lanes;
    };
    auto classify = [&](std::size_t c, const std::vector<Near>& near, std::vector<Partial>& partial,
                        auto&& pair, auto&& packed, auto&& other) {
        const Cluster cl = clusters_[c];
        constexpr std::uint32_t all_lanes = (1u << Cluster::capacity) - 1;
        for (std::uint32_t l = 0; l < cl.count; ++l) {
            partial.clear();
            for (const Near& e : near) {
                if (!(e.members >> l & 1u)) continue;
                const Cluster d = clusters_[e.cluster];
                if (e.cluster == c) continue;  // the pair loop's own
                if (!d.owned) {
                    other(l, e.cluster);
                } else if (before(c, e.cluster)) {
                    if (slab_of_[e.cluster] != slab_of_[c] &&
                        slab_of_[e.cluster] != next_slab(slab_of_[c]))
                        throw std::logic_error("VerletList: a listed cluster beyond the next slab");
                    const auto lanes =
                        static_cast<std::uint32_t>(e.lanes >> (Cluster::capacity * l) & all_lanes);
                    if (!d.full())
                        other(l, e.cluster);
                    else if (lanes == all_lanes)
                        pair(l, e.cluster);
                    else
                        partial.push_back({e.cluster, lanes});
                }
            }
            std::stable_sort(partial.begin(), partial.end(), [](Partial a, Partial b) {
                return std::popcount(a.lanes) > std::popcount(b.lanes);
            });
            // paired: lanes = 0 (its own lanes are never empty)
            for (std::size_t a = 0; a < partial.size(); ++a) {
                if (partial[a].lanes == 0) continue;
                for (std::size_t b = a + 1; b < partial.size(); ++b) {
                    if (partial[b].lanes == 0 || (partial[a].lanes & partial[b].lanes) != 0)
                        continue;
                    const bool a_first = partial[a].cluster < partial[b].cluster;
                    const Partial one = a_first ? partial[a] : partial[b];
                    const Partial two = a_first ? partial[b] : partial[a];
                    packed(l, PackedPair{one.cluster, two.cluster, one.lanes});
                    partial[a].lanes = partial[b].lanes = 0;
                    break;
                }
            }
            for (const Partial& e : partial)
                if (e.lanes != 0) pair(l, e.cluster);
        }
    };
    // Two passes, so that the lists are written in place (no second copy of them at the peak):
    // count, then fill, each particle's pair entries first and then its others. The pair
    // entries are sorted after the fill (the partial ones left single come after the full).
    offsets_.assign(2 * n + 1, 0);
    packed_offsets_.assign(n + 1, 0);
    entries_.clear();
    packed_.clear();
    for (int pass = 0; pass < 2; ++pass) {
#pragma omp parallel if (n >= particles::parallel_threshold)
        {
            std::vector<std::size_t> cells;
            std::vector<Near> near;
            std::vector<Partial> partial;
#pragma omp for schedule(dynamic, 64)
            for (std::size_t c = 0; c < clusters; ++c) {
                if (!clusters_[c].owned) continue;
                collect(c, cells, near);
                const std::size_t first = clusters_[c].first;
                if (pass == 0) {
                    classify(
                        c, near, partial,
                        [&](std::uint32_t l, std::uint32_t) { ++offsets_[2 * (first + l) + 1]; },
                        [&](std::uint32_t l, PackedPair) { ++packed_offsets_[first + l + 1]; },
                        [&](std::uint32_t l, std::uint32_t) { ++offsets_[2 * (first + l) + 2]; });
                    continue;
                }
                std::size_t pairs_at[Cluster::capacity], packed_at[Cluster::capacity],
                    others_at[Cluster::capacity];
                for (std::uint32_t l = 0; l < clusters_[c].count; ++l)
                    pairs_at[l] = offsets_[2 * (first + l)],
                    packed_at[l] = packed_offsets_[first + l],
                    others_at[l] = offsets_[2 * (first + l) + 1];
                classify(
                    c, near, partial,
                    [&](std::uint32_t l, std::uint32_t e) { entries_[pairs_at[l]++] = e; },
                    [&](std::uint32_t l, PackedPair e) { packed_[packed_at[l]++] = e; },
                    [&](std::uint32_t l, std::uint32_t e) { entries_[others_at[l]++] = e; });
                for (std::uint32_t l = 0; l < clusters_[c].count; ++l) {
                    const std::size_t i = first + l;
                    std::sort(entries_.begin() + static_cast<std::ptrdiff_t>(offsets_[2 * i]),
                              entries_.begin() + static_cast<std::ptrdiff_t>(offsets_[2 * i + 1]));
                    std::sort(packed_.begin() + static_cast<std::ptrdiff_t>(packed_offsets_[i]),
                              packed_.begin() + static_cast<std::ptrdiff_t>(packed_offsets_[i + 1]),
                              [](PackedPair a, PackedPair b) { return a.first < b.first; });
                }
            }
        }
        if (pass == 0) {
            for (std::size_t k = 0; k < 2 * n; ++k) offsets_[k + 1] += offsets_[k];
            for (std::size_t k = 0; k < n; ++k) packed_offsets_[k + 1] += packed_offsets_[k];
            entries_.resize(offsets_[2 * n]);
            packed_.resize(packed_offsets_[n]);
        }
    }
    pair_entries_ = 0;
    for (std::size_t i = 0; i < n; ++i) pair_entries_ += offsets_[2 * i + 1] - offsets_[2 * i];
    order_slabs_by_entries();
    x_build_.assign(s.x.begin(), s.x.end());
    y_build_.assign(s.y.begin(), s.y.end());
    z_build_.assign(s.z.begin(), s.z.end());
    kappa_h_max_build_ = kappa_h_max;
    skin_ = skin;
    cross_body_ = cross_body;
    ++builds_;
}

bool VerletList::needs_rebuild(const particles::ParticleState& s,
                               const particles::ParticleTags& tags, double kappa_h_max,
                               const parallel::Communicator& comm) const {
    const std::size_t n = s.size();
    if (comm.max(x_build_.size() != n ? 1 : 0) != 0) return true;
    // Mean displacement of each body since the build (zero shift if pairs cross bodies):
    // Σ dx, Σ dy, Σ dz and the count per body over the owned particles of every rank.
    // Summed in blocks of a fixed size, the blocks in order: the same for any number of threads.
    std::vector<double> shift(8, 0.0);
    if (!cross_body_) {
        constexpr std::size_t block = 4096;
        const std::size_t blocks = (n + block - 1) / block;
        std::vector<double> partial(shift.size() * blocks, 0.0);
#pragma omp parallel for schedule(static) if (n >= particles::parallel_threshold)
        for (std::size_t b = 0; b < blocks; ++b) {
            double* sums = partial.data() + shift.size() * b;
            for (std::size_t i = b * block; i < std::min(n, (b + 1) * block); ++i) {
                if (!tags.owned[i]) continue;
                double* d = sums + 4 * static_cast<std::size_t>(tags.body[i]);
                d[0] += s.x[i] - x_build_[i];
                d[1] += s.y[i] - y_build_[i];
                d[2] += s.z[i] - z_build_[i];
                d[3] += 1.0;
            }
        }
        for (std::size_t b = 0; b < blocks; ++b)
            for (std::size_t k = 0; k < shift.size(); ++k)
                shift[k] += partial[shift.size() * b + k];
        comm.sum(shift);
        for (std::size_t b = 0; b < 2; ++b)
            for (std::size_t k = 0; k < 3; ++k) shift[4 * b + k] /= std::max(shift[4 * b + 3], 1.0);
    }
    double d2_max = 0;  // a maximum: the same for any number of threads
#pragma omp parallel for schedule(static) \
    reduction(max                         \
              : d2_max) if (n >= particles::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) {
        if (!tags.owned[i]) continue;
        const double* d = shift.data() + 4 * static_cast<std::size_t>(tags.body[i]);
        const double dx = s.x[i] - x_build_[i] - d[0];
        const double dy = s.y[i] - y_build_[i] - d[1];
        const double dz = s.z[i] - z_build_[i] - d[2];
        d2_max = std::max(d2_max, dx * dx + dy * dy + dz * dz);
    }
    d2_max = comm.max(d2_max);
    return 2.0 * std::sqrt(d2_max) + (kappa_h_max - kappa_h_max_build_) >= skin_;
}

}  // namespace tribosph::neighbors
