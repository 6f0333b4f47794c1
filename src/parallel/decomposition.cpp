#include "parallel/decomposition.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "parallel/bounding_box.hpp"

namespace tribosph::parallel {
namespace {

/// Keeps the particles for which keep(i) holds (no copy when that is all of them).
template <class Keep>
void keep_if(const FieldSet& fields, Keep&& keep) {
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < fields.size(); ++i)
        if (keep(i)) kept.push_back(i);
    if (kept.size() != fields.size()) fields.select(kept);
}

/// Grows every array of `all` by the rows (of `set`'s width) in `rows` and sets them in `set`'s
/// arrays (a subset of `all`'s; the others get zeros); returns the index of the first new
/// particle.
std::size_t append_rows(const FieldSet& all, const FieldSet& set, const std::vector<double>& rows) {
    const std::size_t first = all.size(), w = set.width();
    all.resize(first + rows.size() / w);
    for (std::size_t k = 0, i = first; k < rows.size(); k += w, ++i) set.unpack(i, rows.data() + k);
    return first;
}

std::size_t index_of_gid(const std::vector<std::uint32_t>& sorted_gid, std::uint32_t gid) {
    const auto it = std::lower_bound(sorted_gid.begin(), sorted_gid.end(), gid);
    if (it == sorted_gid.end() || *it != gid)
        throw std::logic_error("decomposition: a particle's global id is missing on its rank");
    return static_cast<std::size_t>(it - sorted_gid.begin());
}

}  // namespace

std::vector<int> Decomposition::owners(const LocalParticles& p) const {
    const std::size_t n = p.fields.size();
    std::vector<double> mean(6, 0.0);  // Σx, Σy and count per body
    for (std::size_t i = 0; i < n; ++i) {
        if (!(*p.owned)[i]) continue;
        const auto b = static_cast<std::size_t>((*p.body)[i]);
        mean[b] += (*p.x)[i];
        mean[2 + b] += (*p.y)[i];
        mean[4 + b] += 1.0;
    }
    comm_.sum(mean);
    std::vector<int> owner(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto b = static_cast<std::size_t>((*p.body)[i]);
        const double count = std::max(mean[4 + b], 1.0);
        owner[i] =
            cuts_.owner((*p.body)[i], (*p.x)[i] - mean[b] / count, (*p.y)[i] - mean[2 + b] / count);
    }
    return owner;
}

void Decomposition::drop_ghosts(LocalParticles& p) {
    keep_if(p.fields, [&](std::size_t i) { return (*p.owned)[i] != 0; });
    for (auto& v : send_) v.clear();
    for (auto& v : ghost_) v.clear();
    owned_count_ = p.fields.size();
    ghost_count_ = 0;
}

void Decomposition::redistribute(LocalParticles& p, double halo_radius) {
    drop_ghosts(p);
    const std::vector<int> owner = owners(p);
    const auto ranks = static_cast<std::size_t>(comm_.size());
    std::vector<std::vector<std::size_t>> leaving(ranks);  // by new owner
    for (std::size_t i = 0; i < owner.size(); ++i)
        if (owner[i] != comm_.rank()) leaving[static_cast<std::size_t>(owner[i])].push_back(i);
    std::vector<double> send;
    std::vector<std::size_t> counts(ranks), received;
    for (std::size_t r = 0; r < ranks; ++r) {
        for (const std::size_t i : leaving[r]) p.fields.pack(i, send);
        counts[r] = leaving[r].size() * p.fields.width();
    }
    keep_if(p.fields, [&](std::size_t i) { return owner[i] == comm_.rank(); });
    const std::size_t before = p.fields.size();
    append_rows(p.fields, p.fields, comm_.exchange(send, counts, received));
    arrivals_ = p.fields.size() - before;
    build_halo(p, halo_radius);
}

void Decomposition::build_halo(LocalParticles& p, double halo_radius) {
    drop_ghosts(p);
    const std::size_t n = p.fields.size();
    const auto ranks = static_cast<std::size_t>(comm_.size());

    // Bounding box of this rank's particles of each body at the decomposition positions.
    std::vector<double> mine;
    BoundingBox own[2];
    for (std::size_t i = 0; i < n; ++i)
        own[static_cast<std::size_t>((*p.body)[i])].add((*p.x)[i], (*p.y)[i], (*p.z)[i]);
    for (const BoundingBox& b : own) b.append_to(mine);
    const std::vector<double> boxes = comm_.all_gather(mine);

    const double r2 = halo_radius * halo_radius;
    std::vector<double> send;  // the halo fields of the ghosts for each rank, rank by rank
    std::vector<std::size_t> counts(ranks), received;
    std::vector<std::vector<std::uint32_t>> sent(ranks);
    for (std::size_t r = 0; r < ranks; ++r) {
        if (static_cast<int>(r) == comm_.rank()) continue;
        const BoundingBox theirs[2] = {BoundingBox::from_row(boxes.data() + 12 * r),
                                       BoundingBox::from_row(boxes.data() + 12 * r + 6)};
        // Which of their bodies' boxes each of ours may send to (skipping far ranks at once).
        bool reach[2][2] = {};
        for (std::size_t a = 0; a < 2; ++a)
            for (std::size_t b = 0; b < 2; ++b)
                reach[a][b] =
                    (cross_body_ || a == b) && own[a].distance2(theirs[b], periodic_) <= r2;
        if (!reach[0][0] && !reach[0][1] && !reach[1][0] && !reach[1][1]) continue;
        for (std::size_t i = 0; i < n; ++i) {
            const auto a = static_cast<std::size_t>((*p.body)[i]);
            const BoundingBox at = BoundingBox::point((*p.x)[i], (*p.y)[i], (*p.z)[i]);
            bool needed = false;
            for (std::size_t b = 0; b < 2; ++b)
                needed = needed || (reach[a][b] && at.distance2(theirs[b], periodic_) <= r2);
            if (!needed) continue;
            p.halo.pack(i, send);
            sent[r].push_back((*p.gid)[i]);
        }
        counts[r] = sent[r].size() * p.halo.width();
    }
    std::size_t next = append_rows(p.fields, p.halo, comm_.exchange(send, counts, received));
    std::vector<std::vector<std::uint32_t>> ghosts(ranks);  // by owner
    for (std::size_t r = 0; r < ranks; ++r)
        for (std::size_t k = 0; k < received[r] / p.halo.width(); ++k, ++next) {
            (*p.owned)[next] = 0;
            ghosts[r].push_back((*p.gid)[next]);
        }
    owned_count_ = n;
    ghost_count_ = p.fields.size() - n;

    if (!std::is_sorted(p.gid->begin(), p.gid->end())) {
        std::vector<std::size_t> order(p.fields.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return (*p.gid)[a] < (*p.gid)[b]; });
        p.fields.select(order);
    }

    send_.assign(ranks, {});
    ghost_.assign(ranks, {});
    for (std::size_t r = 0; r < ranks; ++r) {
        for (const std::uint32_t g : sent[r]) send_[r].push_back(index_of_gid(*p.gid, g));
        for (const std::uint32_t g : ghosts[r]) ghost_[r].push_back(index_of_gid(*p.gid, g));
    }
}

void Decomposition::update_ghosts(const FieldSet& fields) const {
    if (comm_.size() == 1) return;
    const std::size_t w = fields.width();
    std::vector<double> send;
    std::vector<std::size_t> counts(send_.size()), received;
    for (std::size_t r = 0; r < send_.size(); ++r) {
        for (const std::size_t i : send_[r]) fields.pack(i, send);
        counts[r] = send_[r].size() * w;
    }
    const std::vector<double> from = comm_.exchange(send, counts, received);
    const double* row = from.data();
    for (std::size_t r = 0; r < ghost_.size(); ++r)
        for (const std::size_t i : ghost_[r]) fields.unpack(i, row), row += w;
}

}  // namespace tribosph::parallel
