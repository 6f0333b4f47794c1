#include "reference_case.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "config/config_loader.hpp"
#include "integrate/simulation.hpp"
#ifdef _OPENMP
#include <omp.h>
#endif

namespace tribosph::bench {
namespace {

struct Preset {
    const char* name;
    const char* config_file;  ///< relative to the source tree
    bool large;               ///< ~1 s per rate evaluation: a few iterations only
};

constexpr Preset presets[] = {{"16k", "configs/paper/reference-16k.toml", false},
                              {"432k", "configs/paper/reference-432k.toml", true}};

constexpr benchmark::IterationCount large_case_iterations = 3;

std::unique_ptr<ReferenceCase> build_case(const Preset& preset) {
    const auto config =
        config::load_config(std::string(TRIBOSPH_SOURCE_DIR) + "/" + preset.config_file, {});
    // Only the initial state is kept: the simulation, its state copies and its list are dropped.
    const integrate::Simulation sim(config);
    auto rc = std::make_unique<ReferenceCase>(ReferenceCase{
        sim.sph_model(), sim.state(), sim.tags(), sim.derived(), sim.rates(), {}, {}, 0, 0, 0});
    const auto& h = rc->derived.h;
    rc->kappa_h_max = rc->sph.kappa * *std::max_element(h.begin(), h.end());
    rc->skin = config.neighbors.skin_h * sim.cg().h0_max_m;
    rc->neighbours_in_cutoff = sim.cg().substrate.neighbours_in_cutoff;
    rc->list.build(rc->state, rc->tags, rc->kappa_h_max, rc->skin, rc->sph.cross_body);
    return rc;
}

ReferenceCase& reference_case(const Preset& preset) {
    static std::map<const Preset*, std::unique_ptr<ReferenceCase>> cache;
    auto& rc = cache[&preset];
    if (!rc) rc = build_case(preset);
    return *rc;
}

std::vector<int> thread_counts() {
#ifdef _OPENMP
    const int all = omp_get_max_threads();
#else
    const int all = 1;
#endif
    return all > 1 ? std::vector<int>{1, all} : std::vector<int>{1};
}

void set_threads([[maybe_unused]] int threads) {
#ifdef _OPENMP
    omp_set_num_threads(threads);
#endif
}

}  // namespace

void register_case_benchmark(const char* name, CaseBenchmark body) {
    for (const Preset& preset : presets) {
        for (const int threads : thread_counts()) {
            const std::string full =
                std::string(name) + "/" + preset.name + "/threads:" + std::to_string(threads);
            auto* b = benchmark::RegisterBenchmark(
                full.c_str(), [&preset, threads, body](benchmark::State& state) {
                    ReferenceCase& rc = reference_case(preset);
                    set_threads(threads);
                    body(state, rc);
                });
            b->UseRealTime()->Unit(benchmark::kMillisecond);
            if (preset.large) b->Iterations(large_case_iterations);
        }
    }
}

}  // namespace tribosph::bench
