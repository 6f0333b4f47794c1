#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "particles/periodic_box.hpp"

namespace tribosph::parallel {

/// An axis-aligned box [lo, hi] around a set of points (empty until the first is added): what a
/// rank tells the others of where its particles are, so that each sends it the particles near
/// them (halos, interface layers).
struct BoundingBox {
    static constexpr double inf = std::numeric_limits<double>::infinity();
    std::array<double, 3> lo{inf, inf, inf}, hi{-inf, -inf, -inf};

    bool empty() const { return lo[0] > hi[0]; }
    void add(double x, double y, double z) {
        const double p[3] = {x, y, z};
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    }
    static BoundingBox point(double x, double y, double z) { return {{x, y, z}, {x, y, z}}; }

    /// The squared distance between the nearest points of two boxes (0 when they overlap;
    /// infinite when one is empty), along a periodic axis of the minimum images (a lower bound of
    /// the distance between any point of one and any point of the other's images).
    double distance2(const BoundingBox& o, particles::PeriodicBox periodic) const {
        if (empty() || o.empty()) return inf;
        double d2 = 0;
        for (int k = 0; k < 3; ++k) {
            double gap = std::max({o.lo[k] - hi[k], 0.0, lo[k] - o.hi[k]});
            if (periodic.enabled(k)) {
                const double centres =
                    periodic.separation(k, 0.5 * (lo[k] + hi[k] - o.lo[k] - o.hi[k]));
                gap = std::max(0.0, std::abs(centres) - 0.5 * (hi[k] - lo[k] + o.hi[k] - o.lo[k]));
            }
            d2 += gap * gap;
        }
        return d2;
    }

    /// Appends lo and hi (6 numbers) to `out`; from_row reads them back.
    void append_to(std::vector<double>& out) const {
        out.insert(out.end(), lo.begin(), lo.end());
        out.insert(out.end(), hi.begin(), hi.end());
    }
    static BoundingBox from_row(const double* row) {
        return {{row[0], row[1], row[2]}, {row[3], row[4], row[5]}};
    }
};

}  // namespace tribosph::parallel
