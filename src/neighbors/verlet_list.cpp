#include "neighbors/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "particles/parallel_threshold.hpp"

namespace tribosph::neighbors {

void VerletList::group_into_clusters(const particles::ParticleTags& tags) {
    clusters_.clear();
    const std::size_t n = tags.owned.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (!tags.owned[i]) continue;
        const auto index = static_cast<std::uint32_t>(i);
        if (!clusters_.empty()) {
            Cluster& last = clusters_.back();
            const std::uint32_t first = last.first;
            if (last.count < Cluster::capacity && first + last.count == index &&
                tags.body[first] == tags.body[i] &&
                tags.gid[first] / Cluster::capacity == tags.gid[i] / Cluster::capacity) {
                ++last.count;
                continue;
            }
        }
        clusters_.push_back({index, 1});
    }
}

void VerletList::build(const particles::ParticleState& s, const particles::ParticleTags& tags,
                       double kappa_h_max, double skin, bool cross_body,
                       particles::PeriodicY periodic) {
    const std::size_t n = s.size();
    const double radius = kappa_h_max + skin;
    const double r2_list = radius * radius;
    std::vector<std::uint32_t> all(n);
    std::iota(all.begin(), all.end(), 0u);
    grid_.build(s.x, s.y, s.z, all, radius, periodic);
    group_into_clusters(tags);
    const std::size_t clusters = clusters_.size();

    // Calls emit(j) for each particle j within r_list of a member of cluster c, in cell order:
    // the cells around its members (each cell once), every particle in them tested against all
    // members (a fixed-length loop; lanes beyond the cluster repeat its first member).
    auto collect = [&](std::size_t c, std::vector<std::size_t>& cells, auto&& emit) {
        cells.clear();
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
        // The members' bounding box grown by r_list: a cheap first test (y as a minimum image
        // about the box centre, the members being within r_list of each other).
        double lo[3] = {mx[0], my[0], mz[0]}, hi[3] = {mx[0], my[0], mz[0]};
        for (std::uint32_t l = 1; l < cl.count; ++l) {
            const double y = my[0] + periodic.separation(my[l] - my[0]);
            lo[0] = std::min(lo[0], mx[l]), hi[0] = std::max(hi[0], mx[l]);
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
                if (std::abs(xj - centre[0]) > reach[0] || std::abs(zj - centre[2]) > reach[2] ||
                    std::abs(periodic.separation(yj - centre[1])) > reach[1])
                    continue;
                bool any = false;
                for (std::size_t l = 0; l < Cluster::capacity; ++l) {
                    const double dx = mx[l] - xj, dz = mz[l] - zj;
                    const double dy = periodic.separation(my[l] - yj);
                    any |= dx * dx + dy * dy + dz * dz < r2_list;
                }
                if (any) emit(j);
            }
    };
    // Two passes, so that the lists are written in place (no second copy of them at the peak):
    // count, then fill and sort each cluster's range.
    offsets_.assign(clusters + 1, 0);
    indices_.clear();
    for (int pass = 0; pass < 2; ++pass) {
#pragma omp parallel if (n >= particles::parallel_threshold)
        {
            std::vector<std::size_t> cells;
#pragma omp for schedule(dynamic, 64)
            for (std::size_t c = 0; c < clusters; ++c) {
                if (pass == 0) {
                    std::size_t count = 0;
                    collect(c, cells, [&](std::uint32_t) { ++count; });
                    offsets_[c + 1] = count;
                    continue;
                }
                std::uint32_t* const first = indices_.data() + offsets_[c];
                std::uint32_t* out = first;
                collect(c, cells, [&](std::uint32_t j) { *out++ = j; });
                std::sort(first, out);
            }
        }
        if (pass == 0) {
            for (std::size_t c = 0; c < clusters; ++c) offsets_[c + 1] += offsets_[c];
            indices_.resize(offsets_[clusters]);
        }
    }
    x_build_ = s.x;
    y_build_ = s.y;
    z_build_ = s.z;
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
    std::vector<double> shift(8, 0.0);
    if (!cross_body_) {
        for (std::size_t i = 0; i < n; ++i) {
            if (!tags.owned[i]) continue;
            double* d = shift.data() + 4 * static_cast<std::size_t>(tags.body[i]);
            d[0] += s.x[i] - x_build_[i];
            d[1] += s.y[i] - y_build_[i];
            d[2] += s.z[i] - z_build_[i];
            d[3] += 1.0;
        }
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
