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

    // The particles within r_list of a member of cluster c, each once (a per-thread stamp
    // array marks those already taken), in ascending order.
    auto collect = [&](std::size_t c, std::vector<std::uint32_t>& stamp,
                       std::vector<std::uint32_t>& out) {
        out.clear();
        const Cluster cl = clusters_[c];
        const auto mark = static_cast<std::uint32_t>(c + 1);
        for (std::uint32_t i = cl.first; i < cl.first + cl.count; ++i)
            grid_.for_each_candidate(s.x[i], s.y[i], s.z[i], [&](std::uint32_t j) {
                if (stamp[j] == mark || (!cross_body && tags.body[j] != tags.body[i])) return;
                const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j];
                const double dy = periodic.separation(s.y[i] - s.y[j]);
                if (dx * dx + dy * dy + dz * dz >= r2_list) return;
                stamp[j] = mark;
                out.push_back(j);
            });
    };
    offsets_.assign(clusters + 1, 0);
    indices_.clear();
    for (int pass = 0; pass < 2; ++pass) {  // count, then fill
#pragma omp parallel if (n >= particles::parallel_threshold)
        {
            std::vector<std::uint32_t> stamp(n, 0), found;
#pragma omp for schedule(dynamic, 64)
            for (std::size_t c = 0; c < clusters; ++c) {
                collect(c, stamp, found);
                if (pass == 0) {
                    offsets_[c + 1] = found.size();
                    continue;
                }
                std::sort(found.begin(), found.end());
                std::copy(found.begin(), found.end(),
                          indices_.begin() + static_cast<std::ptrdiff_t>(offsets_[c]));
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
