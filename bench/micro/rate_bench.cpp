// One SPH rate evaluation, sph::update_derived_fields + sph::compute_sph_rates (eqs. 1–3, 5,
// 7–9), on the reference cases, with the neighbour list fixed (not rebuilt): all rates, or one
// of the staggered scheme's two passes.
#include <benchmark/benchmark.h>

#include "reference_case.hpp"
#include "sph/sph_rates.hpp"

namespace tribosph::bench {
namespace {

/// Counters: particles/s; pairs/s = distinct pairs within the cutoff per second, N n̄ / 2 per
/// evaluation (n̄ = neighbours_in_cutoff of an interior particle, so at the surfaces it counts
/// more than there are); lane_pairs/s = pairs the cluster loop computes (list vectors × 8 lanes,
/// beyond the cutoff and padding lanes included); list_per_particle = list vectors per
/// particle (a packed entry's two clusters one vector); lanes_used = N n̄ / 2 / lane pairs.
template <sph::RatePass Pass>
void sph_rates(benchmark::State& state, ReferenceCase& rc) {
    for (auto _ : state) {
        sph::update_derived_fields(rc.sph, rc.state, rc.tags, rc.derived);
        // step_dt = 0: the state pass's kernel at the step's start then sits at the same r, at
        // the same cost
        sph::compute_sph_rates(rc.sph, rc.state, rc.tags, rc.derived, rc.list, rc.rates, Pass,
                               rc.workspace, 0.0);
        benchmark::DoNotOptimize(rc.rates.ax.data());
        benchmark::DoNotOptimize(rc.rates.dsxx.data());
        benchmark::ClobberMemory();
    }
    const auto n = static_cast<double>(rc.size());
    const auto n_bar = static_cast<double>(rc.neighbours_in_cutoff);
    const auto lane_pairs =
        static_cast<double>(rc.list.vector_entries()) * neighbors::Cluster::capacity;
    constexpr auto rate = benchmark::Counter::kIsIterationInvariantRate;
    state.counters["particles/s"] = benchmark::Counter(n, rate);
    state.counters["pairs/s"] = benchmark::Counter(n * n_bar / 2, rate);
    state.counters["lane_pairs/s"] = benchmark::Counter(lane_pairs, rate);
    state.counters["list_per_particle"] = static_cast<double>(rc.list.vector_entries()) / n;
    state.counters["lanes_used"] = n * n_bar / 2 / lane_pairs;
}

/// The same pass with run.precision = "mixed" (sph::MixedPairs; the copies to float included).
template <sph::RatePass Pass>
void sph_rates_mixed(benchmark::State& state, ReferenceCase& rc) {
    rc.sph.mixed_precision = true;
    sph_rates<Pass>(state, rc);
    rc.sph.mixed_precision = false;
}

// SphRates: every rate (the kdk scheme's one pass); SphRatesState and SphRatesAccelerations:
// the staggered scheme's two passes (RatePass); …Mixed: in mixed precision.
[[maybe_unused]] const bool registered =
    (register_case_benchmark("SphRates", sph_rates<sph::RatePass::all>),
     register_case_benchmark("SphRatesState", sph_rates<sph::RatePass::state>),
     register_case_benchmark("SphRatesAccelerations", sph_rates<sph::RatePass::accelerations>),
     register_case_benchmark("SphRatesStateMixed", sph_rates_mixed<sph::RatePass::state>),
     register_case_benchmark("SphRatesAccelerationsMixed",
                             sph_rates_mixed<sph::RatePass::accelerations>),
     true);

}  // namespace
}  // namespace tribosph::bench
