#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tribosph::neighbors {

/// Uniform cell grid over a set of points (a counting sort into cubic cells of edge ≥ the search
/// radius). Every point within `cell_size` of a query lies in the 27 cells around the query's
/// (clamped) cell, also for queries outside the grid's bounding box.
class CellGrid {
public:
    /// Bins the points `ids` (indices into x, y, z) into cells of edge `cell_size`.
    void build(const std::vector<double>& x, const std::vector<double>& y,
               const std::vector<double>& z, const std::vector<std::uint32_t>& ids, double cell_size);

    /// Calls f(j) for every binned point j in the 27 cells around (px, py, pz), in a fixed order.
    template <class F>
    void for_each_candidate(double px, double py, double pz, F&& f) const {
        const std::array<long, 3> c = cell_of(px, py, pz);
        for (long cz = std::max(c[2] - 1, 0L); cz <= std::min(c[2] + 1, dims_[2] - 1); ++cz)
            for (long cy = std::max(c[1] - 1, 0L); cy <= std::min(c[1] + 1, dims_[1] - 1); ++cy)
                for (long cx = std::max(c[0] - 1, 0L); cx <= std::min(c[0] + 1, dims_[0] - 1); ++cx) {
                    const std::size_t cell = static_cast<std::size_t>((cz * dims_[1] + cy) * dims_[0] + cx);
                    for (std::size_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k)
                        f(sorted_[k]);
                }
    }

private:
    std::array<long, 3> cell_of(double px, double py, double pz) const {
        const double p[3] = {px, py, pz};
        std::array<long, 3> c{};
        for (int k = 0; k < 3; ++k) {
            const long ck = static_cast<long>(std::floor((p[k] - origin_[k]) * inv_cell_));
            c[k] = std::clamp(ck, 0L, dims_[k] - 1);
        }
        return c;
    }

    std::array<double, 3> origin_{};
    std::array<long, 3> dims_{1, 1, 1};
    double inv_cell_ = 1.0;
    std::vector<std::size_t> cell_start_;
    std::vector<std::uint32_t> sorted_;
};

}  // namespace tribosph::neighbors
