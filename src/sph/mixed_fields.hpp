#pragma once

#include <cstddef>
#include <vector>

#include "neighbors/verlet_list.hpp"
#include "particles/field_allocator.hpp"
#include "particles/particle_state.hpp"
#include "sph/pair_precision.hpp"

namespace tribosph::sph {

/// What the mixed-precision pair loop reads (run.precision = "mixed"), made from the state
/// before each pass: every field in float, and x, v and a^n as offsets from the origin of the
/// particle's cluster (ClusterOrigin, in double: the cluster's first member). The state, the
/// rates and every sum stay double; this is a copy, remade each pass.
class MixedFields {
  public:
    /// The copies of the fields a pass reads (ρ and c with `stresses`, a^n with
    /// `accelerations`; the rest always) and the views of them.
    PairInputs<float> fill(const particles::ParticleState& state,
                           const particles::ParticleTags& tags,
                           const particles::DerivedFields& derived, const particles::Rates& rates,
                           const neighbors::VerletList& list, bool stresses, bool accelerations);

  private:
    enum Field : std::size_t {
        x,
        y,
        z,
        vx,
        vy,
        vz,
        ax,
        ay,
        az,
        rho,
        mass,
        h,
        c,
        vol,
        txx,
        tyy,
        tzz,
        txy,
        txz,
        tyz,
        count
    };
    std::vector<float, particles::FieldAllocator<float>> fields_[count];
    std::vector<ClusterOrigin> origins_;
};

}  // namespace tribosph::sph
