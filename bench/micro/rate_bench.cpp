// One full SPH rate evaluation, sph::update_derived_fields + sph::compute_sph_rates (eqs. 1–3,
// 5, 7–9), on the reference cases, with the neighbour list fixed (not rebuilt).
#include <benchmark/benchmark.h>

#include "reference_case.hpp"
#include "sph/sph_rates.hpp"

namespace tribosph::bench {
namespace {

/// Counters: particles/s; visits/s = neighbour-list entries per second, i.e. each pair counted
/// once per direction (a full list); pairs/s = distinct pairs per second (visits / 2). The list
/// holds the pairs within κ h_max + skin, so visits exceed N n̄ of the lattice within κ h0
/// (n̄ = neighbours_in_cutoff) in the interior and fall short of it at the surfaces.
void sph_rates(benchmark::State& state, ReferenceCase& rc) {
    for (auto _ : state) {
        sph::update_derived_fields(rc.sph, rc.state, rc.tags, rc.derived);
        sph::compute_sph_rates(rc.sph, rc.state, rc.tags, rc.derived, rc.list, rc.rates);
        benchmark::DoNotOptimize(rc.rates.ax.data());
        benchmark::ClobberMemory();
    }
    const auto n = static_cast<double>(rc.size());
    const auto visits = static_cast<double>(rc.list.total_entries());
    constexpr auto rate = benchmark::Counter::kIsIterationInvariantRate;
    state.counters["particles/s"] = benchmark::Counter(n, rate);
    state.counters["visits/s"] = benchmark::Counter(visits, rate);
    state.counters["pairs/s"] = benchmark::Counter(visits / 2, rate);
    state.counters["list_per_particle"] = visits / n;
    state.counters["n_bar_cutoff"] = static_cast<double>(rc.neighbours_in_cutoff);
}

[[maybe_unused]] const bool registered = (register_case_benchmark("SphRates", sph_rates), true);

}  // namespace
}  // namespace tribosph::bench
