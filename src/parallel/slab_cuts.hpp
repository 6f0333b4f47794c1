#pragma once

#include <array>
#include <vector>

#include "particles/particle_state.hpp"

namespace tribosph::parallel {

/// Which rank owns a particle: each body is cut into as many slabs along x as there are ranks,
/// with equal particle counts (to within one lattice plane), in the body's own frame (x minus
/// the body's mean x), so the slider keeps its owners as it slides and, since the bodies are
/// solid, hardly any particle ever changes rank.
class SlabCuts {
  public:
    SlabCuts() = default;
    /// Cuts between lattice planes for `ranks` ranks from the initial positions of every particle.
    static SlabCuts balanced(const std::vector<double>& x, const std::vector<particles::Body>& body,
                             int ranks);

    /// Owner of a particle of `body` at `x_rel` (x minus its body's mean x).
    int owner(particles::Body body, double x_rel) const;

  private:
    std::array<std::vector<double>, 2> cuts_;  ///< ascending, ranks − 1 per body
};

}  // namespace tribosph::parallel
