#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "particles/periodic_box.hpp"

namespace tribosph::neighbors {

/// The region whose cells a CellGrid is laid out in: the box [lo, hi].
struct GridFrame {
    std::array<double, 3> lo{}, hi{};
};

/// Uniform cell grid over a set of points (a counting sort into cells of edge ≥ the search
/// radius). Every point within `cell_size` of a query lies in the 27 cells around the query's
/// (clamped) cell, also for queries outside the grid's bounding box. Along a periodic axis (x
/// and/or y, particles::PeriodicBox) the cells tile [0, L) and the stencil wraps around.
class CellGrid {
  public:
    /// Bins the points `ids` (indices into x, y, z) into cells of edge `cell_size`, laid out
    /// over their bounding box, or over `frame` when given: the cells are then those of a grid
    /// of every point in the frame, of which only the ones around the points binned are held,
    /// so a part of a point set is binned and visited exactly as in the whole set's grid (the
    /// same cells, the same order; InterfaceSprings relies on it).
    void build(std::span<const double> x, std::span<const double> y, std::span<const double> z,
               const std::vector<std::uint32_t>& ids, double cell_size,
               particles::PeriodicBox periodic = {}, const GridFrame* frame = nullptr);

    /// Calls f(cell) for each of the (up to 27, distinct) cells around (px, py, pz), in a fixed
    /// order.
    template <class F>
    void for_each_stencil_cell(double px, double py, double pz, F&& f) const {
        const std::array<long, 3> c = cell_of(px, py, pz);
        long xs[3], ys[3], zs[3];
        const int nx = stencil(0, c[0], xs), ny = stencil(1, c[1], ys), nz = stencil(2, c[2], zs);
        for (int iz = 0; iz < nz; ++iz)
            for (int iy = 0; iy < ny; ++iy)
                for (int ix = 0; ix < nx; ++ix)
                    f(static_cast<std::size_t>((zs[iz] * dims_[1] + ys[iy]) * dims_[0] + xs[ix]));
    }

    /// The points binned in `cell`: [cell_begin(cell), cell_end(cell)).
    const std::uint32_t* cell_begin(std::size_t cell) const {
        return sorted_.data() + cell_start_[cell];
    }
    const std::uint32_t* cell_end(std::size_t cell) const {
        return sorted_.data() + cell_start_[cell + 1];
    }

    /// Calls f(j) for every binned point j in the 27 cells around (px, py, pz), in a fixed order.
    template <class F>
    void for_each_candidate(double px, double py, double pz, F&& f) const {
        for_each_stencil_cell(px, py, pz, [&](std::size_t cell) {
            for (const std::uint32_t* j = cell_begin(cell); j != cell_end(cell); ++j) f(*j);
        });
    }

  private:
    std::array<long, 3> cell_of(double px, double py, double pz) const {
        const double p[3] = {periodic_.in_box(0, px), periodic_.in_box(1, py), pz};
        std::array<long, 3> c{};
        for (int k = 0; k < 3; ++k) {
            const long ck = static_cast<long>(std::floor((p[k] - origin_[k]) * inv_cell_[k]));
            c[k] = std::clamp(ck - first_[k], 0L, dims_[k] - 1);
        }
        return c;
    }

    /// The distinct cells along `axis` of the stencil around cell c (wrapped when that axis is
    /// periodic, clipped to the grid otherwise), in ascending offset; returns how many.
    int stencil(int axis, long c, long (&cells)[3]) const {
        const long dim = dims_[axis];
        int n = 0;
        for (long d = -1; d <= 1; ++d) {
            long k = c + d;
            if (periodic_.enabled(axis)) k = (k + dim) % dim;
            if (k < 0 || k >= dim || std::find(cells, cells + n, k) != cells + n) continue;
            cells[n++] = k;
        }
        return n;
    }

    std::array<double, 3> origin_{};
    std::array<long, 3> first_{};        ///< index of the first cell held in the frame's grid
    std::array<long, 3> dims_{1, 1, 1};  ///< cells held
    std::array<double, 3> inv_cell_{1.0, 1.0, 1.0};
    particles::PeriodicBox periodic_;
    std::vector<std::size_t> cell_start_;
    std::vector<std::uint32_t> sorted_;
};

}  // namespace tribosph::neighbors
