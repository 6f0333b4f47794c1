#include "parallel/grid_cuts.hpp"

#include <algorithm>

namespace tribosph::parallel {
namespace {

/// The first plane of each of `parts` slabs of `planes` lattice planes, then `planes`.
std::vector<long> first_planes(long planes, int parts) {
    std::vector<long> first(static_cast<std::size_t>(parts) + 1);
    for (int p = 0; p <= parts; ++p) first[static_cast<std::size_t>(p)] = planes * p / parts;
    return first;
}

/// The cuts between slabs in the body's frame: plane q of n lies at (q − (n−1)/2) a from the
/// mean, the cut before it at (q − n/2) a (below every plane when q = 0: an empty slab).
std::vector<double> cut_positions(const std::vector<long>& first, double a) {
    const double n = static_cast<double>(first.back());
    std::vector<double> cuts;
    for (std::size_t s = 1; s + 1 < first.size(); ++s)
        cuts.push_back((static_cast<double>(first[s]) - 0.5 * n) * a);
    return cuts;
}

int slab_of(const std::vector<double>& cuts, double rel) {
    return static_cast<int>(std::upper_bound(cuts.begin(), cuts.end(), rel) - cuts.begin());
}

}  // namespace

GridCuts::GridCuts(const model::CgModel& cg, std::array<GridShape, 2> shape) {
    const model::BodyModel* lattices[2] = {&cg.substrate, &cg.slider};
    for (std::size_t b = 0; b < 2; ++b) {
        Body& body = body_[b];
        body.shape = shape[b];
        body.first_x = first_planes(lattices[b]->cells[0], shape[b].px);
        body.first_y = first_planes(lattices[b]->cells[1], shape[b].py);
        body.cut_x = cut_positions(body.first_x, lattices[b]->a_cg_m);
        body.cut_y = cut_positions(body.first_y, lattices[b]->a_cg_m);
    }
}

int GridCuts::owner(particles::Body body, double x_rel, double y_rel) const {
    const Body& b = body_[static_cast<std::size_t>(body)];
    return slab_of(b.cut_x, x_rel) * b.shape.py + slab_of(b.cut_y, y_rel);
}

model::LatticePart GridCuts::home(int rank) const {
    model::LatticePart part;
    for (std::size_t b = 0; b < 2; ++b) {
        const Body& body = body_[b];
        const auto ix = static_cast<std::size_t>(rank / body.shape.py);
        const auto iy = static_cast<std::size_t>(rank % body.shape.py);
        part.block[b] = {body.first_x[ix], body.first_x[ix + 1], body.first_y[iy],
                         body.first_y[iy + 1]};
    }
    return part;
}

}  // namespace tribosph::parallel
