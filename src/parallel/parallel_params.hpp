#pragma once

#include <string>

#include "config/key_constraint.hpp"

namespace tribosph::parallel {

/// [parallel]: how the bodies are cut over the MPI ranks (docs/mpi.md). It changes
/// which rank computes a particle, never the result, so it may change on restart.
struct ParallelParams {
    std::string decomposition = "auto";

    template <class Visitor>
    void visit(Visitor& v) {
        v.choice("decomposition", decomposition, {"auto", "slabs_x", "grid_xy"},
                 "each body cut into P_x x P_y blocks over the ranks, P_x P_y = ranks: \"auto\" "
                 "the shape with the fewest ghosts, \"slabs_x\" P_y = 1, \"grid_xy\" the fewest "
                 "ghosts with P_y >= 2");
    }
};

}  // namespace tribosph::parallel
