#include "parallel/grid_choice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tribosph::parallel {
namespace {

/// Σ over the non-empty slabs of `n` planes cut `parts` ways of the slab's planes with its halo.
long planes_with_halo(long n, int parts, long halo, bool periodic) {
    long sum = 0;
    for (int p = 0; p < parts; ++p) {
        const long lo = n * p / parts, hi = n * (p + 1) / parts;
        if (hi == lo) continue;
        const long below = periodic && parts > 1 ? halo : std::min(halo, lo);
        const long above = periodic && parts > 1 ? halo : std::min(halo, n - hi);
        sum += std::min(n, hi - lo + below + above);
    }
    return sum;
}

/// The most planes, its own and its halo's, of any of the slabs of `n` planes cut `parts` ways.
long widest_with_halo(long n, int parts, long halo, bool periodic) {
    long widest = 0;
    for (int p = 0; p < parts; ++p) {
        const long lo = n * p / parts, hi = n * (p + 1) / parts;
        const long below = periodic && parts > 1 ? halo : std::min(halo, lo);
        const long above = periodic && parts > 1 ? halo : std::min(halo, n - hi);
        widest = std::max(widest, std::min(n, hi - lo + below + above));
    }
    return widest;
}

}  // namespace

long largest_block_with_halo(const model::BodyModel& lattice, GridShape shape, long halo_planes,
                             PeriodicAxes periodic) {
    const auto& n = lattice.cells;
    return widest_with_halo(n[0], shape.px, halo_planes, periodic.x) *
           widest_with_halo(n[1], shape.py, halo_planes, periodic.y) * n[2];
}

PeriodicAxes body_periodicity(const model::CgModel& cg, particles::Body body, PeriodicAxes box) {
    const bool spans =
        body == particles::Body::substrate || cg.layout == model::TrackLayout::periodic_slider;
    return {box.x && spans, box.y};
}

long estimated_ghosts(const model::BodyModel& lattice, GridShape shape, long halo_planes,
                      PeriodicAxes periodic) {
    const auto& n = lattice.cells;
    // Block (ix, iy) holds (w_x + halo_x)(w_y + halo_y) columns with its halo: the sums over
    // ix and over iy multiply.
    const long x = planes_with_halo(n[0], shape.px, halo_planes, periodic.x);
    const long y = planes_with_halo(n[1], shape.py, halo_planes, periodic.y);
    return (x * y - n[0] * n[1]) * n[2];
}

std::array<GridShape, 2> choose_grid(const model::CgModel& cg, int ranks, double halo_radius_m,
                                     const std::string& mode, PeriodicAxes periodic) {
    std::array<GridShape, 2> best;
    const model::BodyModel* lattices[2] = {&cg.substrate, &cg.slider};
    for (std::size_t b = 0; b < 2; ++b) {
        const long halo = static_cast<long>(std::floor(halo_radius_m / lattices[b]->a_cg_m));
        long fewest = std::numeric_limits<long>::max();
        best[b] = {ranks, 1};
        for (int py = 1; py <= ranks; ++py) {  // ascending: fewer y cuts win ties
            if (ranks % py != 0 || (mode == "slabs_x" && py > 1) ||
                (mode == "grid_xy" && py == 1 && ranks > 1))
                continue;
            const GridShape shape{ranks / py, py};
            const long ghosts = estimated_ghosts(
                *lattices[b], shape, halo,
                body_periodicity(cg, b == 0 ? particles::Body::substrate : particles::Body::slider,
                                 periodic));
            if (ghosts < fewest) fewest = ghosts, best[b] = shape;
        }
    }
    return best;
}

}  // namespace tribosph::parallel
