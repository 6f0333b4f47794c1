#include "integrate/growth_probe.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "integrate/simulation.hpp"

namespace tribosph::integrate {

namespace {

double total_energy(const Simulation& sim) {
    const auto& s = sim.state();
    const auto& m = sim.tags().mass;
    double e = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
        e += m[i] * (0.5 * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]) + s.u[i]);
    return e;
}

}  // namespace

void free_the_bodies(config::Config& c) {
    c.model.fixed_substrate_layers = 0;
    c.drive.K_N_m = 0.0;
    c.drive.gamma_dis_per_s = 0.0;
    c.drive.slider_initial_velocity = "rest";
    c.interface.kx_over_K = 0.0;
    c.load.normal_load_uN = 0.0;
}

config::Config free_block_config(const std::string& integrator, double courant) {
    config::Config c;
    c.model.n_l = 3000;
    c.model.slider_um = {5.13, 5.13, 5.13};
    c.model.substrate_um = {5.13, 5.13, 5.13};
    free_the_bodies(c);
    c.sph.av_A = 0.0;
    c.sph.av_B = 0.0;
    c.run.integrator = integrator;
    c.run.courant = courant;
    return c;
}

Growth measure_growth(const config::Config& config, long steps, double amplitude, unsigned seed) {
    Simulation sim(config);
    particles::ParticleState start = sim.state();
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> U(-amplitude, amplitude);
    for (std::size_t i = 0; i < start.size(); ++i)
        start.vx[i] = U(rng), start.vy[i] = U(rng), start.vz[i] = U(rng);
    sim.restore(start, 0);
    const double e0 = total_energy(sim);
    Growth g;
    g.max_energy_ratio = 1.0;
    double e_mid = e0, e = e0;
    long n_mid = 0;
    for (long n = 1; n <= steps; ++n) {
        sim.step();
        e = total_energy(sim);
        g.steps = n;
        g.max_energy_ratio = std::max(g.max_energy_ratio, e / e0);
        if (n == steps / 2) e_mid = e, n_mid = n;
        if (!(e < 1e6 * e0)) {  // also NaN
            g.blew_up = true;
            break;
        }
    }
    if (g.blew_up && g.steps <= n_mid) e_mid = e0, n_mid = 0;  // blew up in the first half
    g.per_step = std::pow(e / e_mid, 0.5 / static_cast<double>(g.steps - n_mid));
    return g;
}

}  // namespace tribosph::integrate
