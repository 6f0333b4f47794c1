// Simulation::check_stability (SPEC §5 instability bounds): each bound is caught, and the
// particle of lowest global id at fault is the one named.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "config/config.hpp"
#include "integrate/growth_probe.hpp"
#include "integrate/simulation.hpp"
#include "single_thread.hpp"

namespace config = tribosph::config;
namespace integrate = tribosph::integrate;
namespace particles = tribosph::particles;

namespace {

/// N_l = 3000: a 4×4×4 slider on an 8×4×4 substrate (192 particles), bodies free.
config::Config small_config() {
    config::Config c;
    c.model.n_l = 3000;
    c.model.slider_um = {3.42, 3.42, 3.42};
    c.model.substrate_um = {6.84, 3.42, 3.42};
    integrate::free_the_bodies(c);
    return c;
}

/// check_stability's message after `change` to the state ("" if none).
std::string problem_after(const std::function<void(particles::ParticleState&)>& change) {
    integrate::Simulation sim(small_config());
    particles::ParticleState s = sim.state();
    change(s);
    sim.restore(s, 0);
    const auto problem = sim.check_stability();
    return problem ? *problem : "";
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(StabilityCheck, EachBoundIsCaughtAndTheLowestParticleAtFaultNamed) {
    const tribosph::testing_support::SingleThread one_thread;
    const config::Config c = small_config();
    EXPECT_EQ(problem_after([](particles::ParticleState&) {}), "");

    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::string non_finite = problem_after([&](particles::ParticleState& s) {
        s.syz[150] = nan;
        s.u[120] = std::numeric_limits<double>::infinity();
    });
    EXPECT_TRUE(contains(non_finite, "particle 120 has a non-finite field")) << non_finite;

    const std::string fast = problem_after([&](particles::ParticleState& s) {
        s.vz[90] = 2.0 * c.run.max_speed_m_s;
        s.sxx[150] = nan;
    });
    EXPECT_TRUE(contains(fast, "particle 90 moves at")) << fast;

    const std::string moved = problem_after([&](particles::ParticleState& s) {
        s.y[10] += 2.0 * c.run.max_displacement_a_cg * 0.855e-6;  // a_CG at N_l = 3000
    });
    EXPECT_TRUE(contains(moved, "particle 10 has moved")) << moved;

    const std::string dense = problem_after(
        [&](particles::ParticleState& s) { s.rho[30] *= 1.01 * c.run.max_density_ratio; });
    EXPECT_TRUE(contains(dense, "particle 30 has density")) << dense;
    const std::string rare = problem_after(
        [&](particles::ParticleState& s) { s.rho[31] /= 1.01 * c.run.max_density_ratio; });
    EXPECT_TRUE(contains(rare, "particle 31 has density")) << rare;
}

}  // namespace
