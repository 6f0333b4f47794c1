// The growth factor per step of each integrator against the Courant number (on the longitudinal
// wave), on the free elastic block of integrate::free_block_config, and what it means for a
// run: the steps in which a round-off perturbation grows by 10 in amplitude.
//
//   build/bench/tribosph_growth [STEPS [PRECISION]]   (default 4000 steps per point; one
//   thread; PRECISION: run.precision, "double" (default) or "mixed")
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "integrate/growth_probe.hpp"

int main(int argc, char** argv) {
    namespace integrate = tribosph::integrate;
    const long steps = argc > 1 ? std::atol(argv[1]) : 4000;
    const std::string precision = argc > 2 ? argv[2] : "double";
    omp_set_num_threads(1);
    std::printf(
        "| integrator | precision | C (longitudinal) | steps run | g - 1 per step | max E/E0 | "
        "steps for x10 in amplitude |\n|---|---|---:|---:|---:|---:|---:|\n");
    struct Point {
        const char* integrator;
        double courant;
    };
    const Point points[] = {
        {"kdk", 0.05},      {"kdk", 0.1},       {"kdk", 0.115},     {"kdk", 0.2},
        {"kdk", 0.3},       {"kdk", 0.4},       {"kdk", 0.6},       {"staggered", 0.1},
        {"staggered", 0.3}, {"staggered", 0.5}, {"staggered", 0.7}, {"staggered", 0.8},
        {"staggered", 0.9}, {"staggered", 1.0}, {"staggered", 1.1}, {"staggered", 1.2},
        {"staggered", 1.3}, {"staggered", 1.4}, {"staggered", 1.6}};
    for (const Point& p : points) {
        auto config = integrate::free_block_config(p.integrator, p.courant);
        config.run.precision = precision;
        const auto g = integrate::measure_growth(config, steps);
        const double excess = g.per_step - 1.0;
        const std::string tenfold =
            excess > 0 ? std::to_string(static_cast<long>(std::log(10.0) / std::log(g.per_step)))
                       : std::string("none");
        std::printf("| %s | %s | %.3g | %ld%s | %.3e | %.4g | %s |\n", p.integrator,
                    precision.c_str(), p.courant, g.steps, g.blew_up ? " (blew up)" : "", excess,
                    g.max_energy_ratio, tenfold.c_str());
        std::fflush(stdout);
    }
}
