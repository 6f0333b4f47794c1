#pragma once

#include <cmath>

namespace tribosph::particles {

/// Optional periodic boundary along y, the width direction (SPEC §2 [choice], key
/// model.periodic_y). Positions are never wrapped (the PT spring anchors stay meaningful);
/// separations use the minimum image.
struct PeriodicY {
    double length = 0.0;  ///< period L_y [m]; 0 = not periodic

    bool enabled() const { return length > 0.0; }
    /// Minimum-image y separation.
    double separation(double dy) const {
        return enabled() ? dy - length * std::nearbyint(dy / length) : dy;
    }
};

}  // namespace tribosph::particles
