#pragma once

#include <array>
#include <string>

#include "model/cg_model.hpp"
#include "parallel/grid_cuts.hpp"

namespace tribosph::parallel {

/// Which axes of the box are periodic (model.periodic_x, model.periodic_y).
struct PeriodicAxes {
    bool x = false;
    bool y = false;
};

/// Ghosts of one body cut into `shape` (summed over the ranks), estimated from its lattice: a
/// block of columns holds ghost copies of the `halo_planes` lattice planes beyond each of its
/// cut faces (across a period too where `periodic` says so), the corners counted whole.
long estimated_ghosts(const model::BodyModel& lattice, GridShape shape, long halo_planes,
                      PeriodicAxes periodic);

/// The most particles, owned and ghosts, that one block of the body cut into `shape` holds: the
/// widest block along x with its halo times the widest along y with its halo, whole columns.
long largest_block_with_halo(const model::BodyModel& lattice, GridShape shape, long halo_planes,
                             PeriodicAxes periodic);

/// The axes along which `body` of `cg` is itself periodic: y with model.periodic_y; x with
/// model.periodic_x for the substrate, and for a slider only when it spans the whole track.
PeriodicAxes body_periodicity(const model::CgModel& cg, particles::Body body, PeriodicAxes box);

/// The grid of each body for `ranks` ranks (parallel.decomposition = `mode`): among the shapes
/// px × py = ranks that `mode` allows ("slabs_x": py = 1; "grid_xy": py ≥ 2; "auto": any), the
/// one with the fewest estimated ghosts for the halo radius `halo_radius_m` (the neighbour-list
/// radius κ h0 + skin); of two as good, the one with fewer cuts along y. Ghosts are what a rank
/// holds beyond its share and what each step sends, so this minimises both.
std::array<GridShape, 2> choose_grid(const model::CgModel& cg, int ranks, double halo_radius_m,
                                     const std::string& mode, PeriodicAxes periodic);

}  // namespace tribosph::parallel
