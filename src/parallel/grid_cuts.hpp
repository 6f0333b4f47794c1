#pragma once

#include <array>
#include <vector>

#include "model/lattice_builder.hpp"
#include "particles/particle_state.hpp"

namespace tribosph::parallel {

/// How one body is cut: `px` slabs along x, each cut into `py` blocks along y (px · py = ranks).
struct GridShape {
    int px = 1, py = 1;
};

/// Which rank owns a particle: each body is cut into a Cartesian grid of px × py blocks of whole
/// lattice columns (every z), with equal column counts to within one lattice plane along each
/// axis (block ix holds the planes [⌊n_x ix/px⌋, ⌊n_x (ix+1)/px⌋)), in the body's own frame (x
/// and y minus the body's mean), so the slider keeps its owners as it slides and, the bodies
/// being solid, hardly any particle ever changes rank. Block (ix, iy) is rank ix · py + iy. The
/// cuts lie halfway between lattice planes, so at t = 0 a rank owns exactly the columns of
/// home(rank), which is what it builds (model::build_lattice).
class GridCuts {
  public:
    GridCuts() = default;
    /// Cuts `cg`'s bodies (substrate, slider) into grids of `shape[body]`.
    GridCuts(const model::CgModel& cg, std::array<GridShape, 2> shape);

    /// Owner of a particle of `body` at (x_rel, y_rel), relative to its body's mean position.
    int owner(particles::Body body, double x_rel, double y_rel) const;
    /// The lattice columns of each body that `rank` owns at t = 0.
    model::LatticePart home(int rank) const;
    GridShape shape(particles::Body body) const {
        return body_[static_cast<std::size_t>(body)].shape;
    }

  private:
    struct Body {
        GridShape shape;
        std::vector<long> first_x, first_y;  ///< first plane of each slab, and the plane count
        std::vector<double> cut_x, cut_y;    ///< cut positions in the body's frame, ascending
    };
    std::array<Body, 2> body_;
};

}  // namespace tribosph::parallel
