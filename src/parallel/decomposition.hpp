#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "parallel/communicator.hpp"
#include "parallel/field_set.hpp"
#include "parallel/grid_cuts.hpp"
#include "particles/periodic_box.hpp"

namespace tribosph::parallel {

/// The particles a rank holds, as views into their owner's arrays (integrate::Simulation):
/// every per-particle array in `fields` (gid, owned and body among them; what a particle that
/// changes rank takes along), those of them a ghost needs in `halo` (the rest are zeros for a
/// ghost, e.g. the rates: only owned particles are integrated), and the positions by which the
/// particles are decomposed (those of the last neighbour-list build).
struct LocalParticles {
    FieldSet fields;
    FieldSet halo;
    std::vector<std::uint32_t>* gid = nullptr;
    std::vector<std::uint8_t>* owned = nullptr;
    const std::vector<particles::Body>* body = nullptr;
    const std::vector<double>*x = nullptr, *y = nullptr, *z = nullptr;
};

/// Domain decomposition (docs/mpi.md). Each rank owns the particles of its blocks
/// (GridCuts) and holds ghost copies of the particles of other ranks that lie within the halo
/// radius (the neighbour-list radius κ h_max + skin) of the bounding box of its own particles of
/// the same body (of any body when SPH crosses bodies; the distance in y a minimum image when y
/// is periodic). A rank's particles, owned and ghosts, are kept sorted by global id, so that
/// every neighbour list, and with it every per-particle sum, has the same order on any number of
/// ranks. A rank starts with the particles it owns (model::build_lattice of GridCuts::home, or
/// its rows of a checkpoint); ownership and ghosts change only when the neighbour list is
/// rebuilt (redistribute); in between, update_ghosts copies the owners' current fields to the
/// ghosts. No rank ever holds more than its own particles and their halo.
class Decomposition {
  public:
    Decomposition() = default;
    Decomposition(Communicator comm, GridCuts cuts, bool cross_body,
                  particles::PeriodicBox periodic)
        : comm_(comm),
          cuts_(std::move(cuts)),
          cross_body_(cross_body),
          periodic_(periodic),
          send_(static_cast<std::size_t>(comm.size())),
          ghost_(static_cast<std::size_t>(comm.size())) {}

    const Communicator& comm() const { return comm_; }
    const GridCuts& cuts() const { return cuts_; }

    /// Drops the ghosts (until the next build_halo). Not collective.
    void drop_ghosts(LocalParticles& p);
    /// Drops the ghosts, sends every particle whose owner changed to its new owner, and builds
    /// the halo of `halo_radius`. Collective.
    void redistribute(LocalParticles& p, double halo_radius);
    /// Receives the ghosts (the halo fields of `p`) for a halo of `halo_radius` around this rank's
    /// owned particles, sorts the particles by gid and records which ghosts to update from
    /// where. Collective.
    void build_halo(LocalParticles& p, double halo_radius);
    /// Copies the owners' values of `fields` (a subset of the LocalParticles arrays, in the
    /// same order of particles) to the ghosts. Collective.
    void update_ghosts(const FieldSet& fields) const;

    std::size_t owned_count() const { return owned_count_; }
    std::size_t ghost_count() const { return ghost_count_; }
    /// Particles that changed rank in the last redistribute (this rank's arrivals).
    std::size_t arrivals() const { return arrivals_; }

  private:
    /// Owner of each held particle at the decomposition positions (relative to its body's mean
    /// position over the owned particles of every rank). Collective.
    std::vector<int> owners(const LocalParticles& p) const;

    Communicator comm_ = Communicator::serial();
    GridCuts cuts_;
    bool cross_body_ = false;
    particles::PeriodicBox periodic_;
    std::vector<std::vector<std::size_t>> send_;   ///< per rank: local indices of its ghosts here
    std::vector<std::vector<std::size_t>> ghost_;  ///< per rank: local indices of ghosts it owns
    std::size_t owned_count_ = 0, ghost_count_ = 0, arrivals_ = 0;
};

}  // namespace tribosph::parallel
