#pragma once

#include "config/key_constraint.hpp"

namespace tribosph::neighbors {

/// [neighbors]: Verlet list with a skin.
struct NeighborParams {
    double skin_h = 0.05;  ///< skin in units of the initial smoothing length

    template <class Visitor>
    void visit(Visitor& v) {
        v.number("skin_h", skin_h, config::Range::positive, "h0",
                 "Verlet skin in units of the initial smoothing length h0");
    }
};

}  // namespace tribosph::neighbors
