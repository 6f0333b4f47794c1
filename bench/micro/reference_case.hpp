#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>

#include "neighbors/verlet_list.hpp"
#include "particles/particle_state.hpp"
#include "sph/sph_model.hpp"
#include "sph/sph_rates.hpp"

namespace tribosph::bench {

/// The input of one rate evaluation of a paper reference case: its initial state (as
/// integrate::Simulation sets it up) and a neighbour list built as Simulation builds it.
struct ReferenceCase {
    sph::SphModel sph;
    particles::ParticleState state;
    particles::ParticleTags tags;
    particles::DerivedFields derived;
    particles::Rates rates;
    neighbors::VerletList list;
    sph::RateWorkspace workspace;   ///< the pair passes' sums beyond rates
    double kappa_h_max = 0;         ///< κ max h, the cutoff the list is built for
    double skin = 0;                ///< neighbors.skin_h · h0
    long neighbours_in_cutoff = 0;  ///< n̄ of an interior particle (CgModel)

    std::size_t size() const { return state.size(); }
};

/// A benchmark body on one reference case, at the OpenMP thread count already set.
using CaseBenchmark = void (*)(benchmark::State&, ReferenceCase&);

/// Registers `name/16k/threads:T` and `name/432k/threads:T` for T = 1 and all threads
/// (omp_get_max_threads), wall-clock timed; the 432k case runs a few iterations only.
/// Each case is built once, on first use, from configs/paper/reference-{16k,432k}.toml.
void register_case_benchmark(const char* name, CaseBenchmark body);

}  // namespace tribosph::bench
