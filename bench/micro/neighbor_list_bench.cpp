// One neighbour-list build (neighbors::VerletList::build: cell grid, clusters, count pass, fill
// pass with a sort per cluster) on the reference cases' initial state, radius κ h_max + skin.
#include <benchmark/benchmark.h>

#include "reference_case.hpp"

namespace tribosph::bench {
namespace {

void verlet_list_build(benchmark::State& state, ReferenceCase& rc) {
    for (auto _ : state) {
        rc.list.build(rc.state, rc.tags, rc.kappa_h_max, rc.skin, rc.sph.cross_body);
        benchmark::ClobberMemory();
    }
    constexpr auto rate = benchmark::Counter::kIsIterationInvariantRate;
    state.counters["particles/s"] = benchmark::Counter(static_cast<double>(rc.size()), rate);
    state.counters["entries/s"] =
        benchmark::Counter(static_cast<double>(rc.list.total_entries()), rate);
}

[[maybe_unused]] const bool registered =
    (register_case_benchmark("VerletListBuild", verlet_list_build), true);

}  // namespace
}  // namespace tribosph::bench
