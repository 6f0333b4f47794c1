#include "neighbors/cell_grid.hpp"

#include <limits>

namespace tribosph::neighbors {

void CellGrid::build(std::span<const double> x, std::span<const double> y,
                     std::span<const double> z, const std::vector<std::uint32_t>& ids,
                     double cell_size, particles::PeriodicBox periodic, const GridFrame* frame) {
    periodic_ = periodic;
    const std::span<const double> coords[3] = {x, y, z};
    GridFrame box;
    box.lo.fill(std::numeric_limits<double>::max());
    box.hi.fill(std::numeric_limits<double>::lowest());
    for (const std::uint32_t i : ids)
        for (int k = 0; k < 3; ++k) {
            box.lo[k] = std::min(box.lo[k], coords[k][i]);
            box.hi[k] = std::max(box.hi[k], coords[k][i]);
        }
    if (ids.empty()) box.lo.fill(0.0), box.hi.fill(0.0);
    const GridFrame& f = frame ? *frame : box;
    origin_ = f.lo;
    first_.fill(0);
    for (int k = 0; k < 3; ++k) {
        inv_cell_[k] = 1.0 / cell_size;
        dims_[k] =
            std::max(1L, static_cast<long>(std::floor((f.hi[k] - f.lo[k]) * inv_cell_[k])) + 1);
    }
    for (int k = 0; k < 2; ++k) {  // along a periodic axis: cells of edge ≥ cell_size tiling
        if (!periodic.enabled(k)) continue;  // [0, L) exactly
        origin_[k] = 0.0;
        dims_[k] = std::max(1L, static_cast<long>(std::floor(periodic.length[k] / cell_size)));
        inv_cell_[k] = static_cast<double>(dims_[k]) / periodic.length[k];
    }
    if (frame && !ids.empty()) {  // hold only the frame's cells from the points' first to last
        const std::array<long, 3> lo = cell_of(box.lo[0], box.lo[1], box.lo[2]);
        const std::array<long, 3> hi = cell_of(box.hi[0], box.hi[1], box.hi[2]);
        for (int k = 0; k < 3; ++k) {
            if (periodic.enabled(k)) continue;  // every cell along it: the stencil wraps
            first_[k] = lo[k];
            dims_[k] = hi[k] - lo[k] + 1;
        }
    }

    const std::size_t n_cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
    std::vector<std::size_t> cell_of_id(ids.size());
    cell_start_.assign(n_cells + 1, 0);
    for (std::size_t n = 0; n < ids.size(); ++n) {
        const std::uint32_t i = ids[n];
        const auto c = cell_of(x[i], y[i], z[i]);
        cell_of_id[n] = static_cast<std::size_t>((c[2] * dims_[1] + c[1]) * dims_[0] + c[0]);
        ++cell_start_[cell_of_id[n] + 1];
    }
    for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
    sorted_.resize(ids.size());
    std::vector<std::size_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t n = 0; n < ids.size(); ++n) sorted_[fill[cell_of_id[n]]++] = ids[n];
}

}  // namespace tribosph::neighbors
