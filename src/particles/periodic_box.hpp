#pragma once

#include <cmath>

namespace tribosph::particles {

/// Optional periodic boundaries of the box (SPEC §2 [choice]): along x, the sliding direction
/// (model.periodic_x: a ring track over the substrate's length L_x), and along y, the width
/// (model.periodic_y). Positions are never wrapped: every particle keeps its unwrapped
/// (continuous) position, so the PT spring anchors (11), the displacement bounds, the sliding
/// distance and the energy ledger see no jumps; every separation takes the minimum image, and
/// whatever bins or shows positions maps them into the box (in_box, image).
struct PeriodicBox {
    double length[3] = {0.0, 0.0, 0.0};  ///< period along x, y [m]; 0 = not periodic (z never is)

    bool enabled(int axis) const { return length[axis] > 0.0; }
    bool any() const { return enabled(0) || enabled(1); }
    /// Minimum-image separation along `axis`.
    double separation(int axis, double d) const {
        return enabled(axis) ? d - length[axis] * std::nearbyint(d / length[axis]) : d;
    }
    double dx(double d) const { return separation(0, d); }
    double dy(double d) const { return separation(1, d); }
    /// How many periods `v` lies beyond the box [0, L) along `axis` (0 when not periodic).
    long image(int axis, double v) const {
        return enabled(axis) ? static_cast<long>(std::floor(v / length[axis])) : 0;
    }
    /// `v` mapped into the box [0, L] along `axis`: v − image · L (L itself only when v lies a
    /// rounding below a multiple of L); unchanged when not periodic.
    double in_box(int axis, double v) const {
        return enabled(axis) ? v - length[axis] * std::floor(v / length[axis]) : v;
    }
};

}  // namespace tribosph::particles
