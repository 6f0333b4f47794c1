#include "neighbors/cell_grid.hpp"

#include <limits>

namespace tribosph::neighbors {

void CellGrid::build(const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& z, const std::vector<std::uint32_t>& ids,
                     double cell_size, particles::PeriodicY periodic) {
    periodic_ = periodic;
    const std::vector<double>* coords[3] = {&x, &y, &z};
    std::array<double, 3> lo, hi;
    lo.fill(std::numeric_limits<double>::max());
    hi.fill(std::numeric_limits<double>::lowest());
    for (const std::uint32_t i : ids)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], (*coords[k])[i]);
            hi[k] = std::max(hi[k], (*coords[k])[i]);
        }
    if (ids.empty()) lo.fill(0.0), hi.fill(0.0);
    origin_ = lo;
    for (int k = 0; k < 3; ++k) {
        inv_cell_[k] = 1.0 / cell_size;
        dims_[k] = std::max(1L, static_cast<long>(std::floor((hi[k] - lo[k]) * inv_cell_[k])) + 1);
    }
    if (periodic.enabled()) {  // cells of edge ≥ cell_size tiling [0, L_y) exactly
        origin_[1] = 0.0;
        dims_[1] = std::max(1L, static_cast<long>(std::floor(periodic.length / cell_size)));
        inv_cell_[1] = static_cast<double>(dims_[1]) / periodic.length;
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
