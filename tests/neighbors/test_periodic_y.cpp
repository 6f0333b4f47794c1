// Periodic boundary across y (model.periodic_y): neighbour lists use the minimum image, and the
// SPH rates of a y-periodic block do not depend on where in y a particle sits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cluster_list_check.hpp"
#include "lattice_block.hpp"
#include "neighbors/verlet_list.hpp"
#include "particles/particle_state.hpp"
#include "sph/sph_model.hpp"
#include "sph/sph_rates.hpp"

namespace {

using namespace tribosph;

constexpr double a = 1e-6;
constexpr int nx = 8, ny = 8, nz = 8;

/// One body on an 8 x 8 x 8 simple-cubic lattice with a shear flow (test::lattice_block).
test::LatticeBlock make_block() {
    return test::lattice_block(nx, ny, nz, a);
}

sph::SphModel model_with(double period) {
    sph::SphParams p;
    sph::SphModel m = sph::SphModel::from(p, 52.5, 7.86);
    m.periodic.length[1] = period;
    return m;
}

TEST(PeriodicY, MinimumImageSeparation) {
    const particles::PeriodicBox p{{0.0, 10.0, 0.0}};
    EXPECT_DOUBLE_EQ(p.dy(9.0), -1.0);
    EXPECT_DOUBLE_EQ(p.dy(-9.5), 0.5);
    EXPECT_DOUBLE_EQ(p.dy(3.0), 3.0);
    EXPECT_DOUBLE_EQ(p.dx(9.0), 9.0);  // x is not periodic here
    EXPECT_DOUBLE_EQ(particles::PeriodicBox{}.dy(9.0), 9.0);
    EXPECT_FALSE(p.enabled(0));
    EXPECT_TRUE(p.enabled(1));
    EXPECT_TRUE(p.any());
    EXPECT_FALSE(particles::PeriodicBox{}.any());
}

TEST(PeriodicY, ListMatchesBruteForceMinimumImage) {
    test::LatticeBlock b = make_block();
    const particles::PeriodicBox periodic{{0.0, ny * a, 0.0}};
    const double radius = 2.5 * a;  // < L_y / 2
    neighbors::VerletList list;
    list.build(b.state, b.tags, radius - 0.1 * a, 0.1 * a, false, periodic);
    ASSERT_GT(list.cluster_count(), 0u);
    test::expect_list_is_brute_force(b.state, b.tags, list, radius, false, periodic);
}

TEST(PeriodicY, RatesDoNotDependOnThePositionInY) {
    test::LatticeBlock b = make_block();
    const sph::SphModel m = model_with(ny * a);
    particles::DerivedFields d;
    particles::Rates r;
    d.resize(b.state.size());
    r.resize(b.state.size());
    sph::update_derived_fields(m, b.state, b.tags, d);
    neighbors::VerletList list;
    // h = 1.2 a (m/rho = a^3); cutoff 3h = 3.6 a < L_y / 2 = 4 a
    const double h_max = *std::max_element(d.h.begin(), d.h.end());
    list.build(b.state, b.tags, m.kappa * h_max, 0.05 * a, false, m.periodic);
    sph::compute_sph_rates(m, b.state, b.tags, d, list, r);
    // Every particle of one x-z column has the same rates, whatever its y (edge or middle).
    double scale = 0, worst = 0;
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
            const std::size_t ref = static_cast<std::size_t>((k * ny + 0) * nx + i);
            for (int j = 1; j < ny; ++j) {
                const std::size_t p = static_cast<std::size_t>((k * ny + j) * nx + i);
                for (const auto* f : {&r.ax, &r.az, &r.du, &r.dsxz, &r.drho}) {
                    scale = std::max(scale, std::abs((*f)[ref]));
                    worst = std::max(worst, std::abs((*f)[p] - (*f)[ref]));
                }
            }
        }
    EXPECT_GT(scale, 0.0);
    EXPECT_LT(worst, 1e-10 * scale) << "worst difference " << worst << " of " << scale;
    // Without the periodic image the edge particles differ from the middle ones.
    const sph::SphModel open = model_with(0.0);
    list.build(b.state, b.tags, open.kappa * h_max, 0.05 * a, false);
    sph::compute_sph_rates(open, b.state, b.tags, d, list, r);
    const std::size_t edge = static_cast<std::size_t>((4 * ny + 0) * nx + 4);
    const std::size_t middle = static_cast<std::size_t>((4 * ny + 4) * nx + 4);
    EXPECT_GT(std::abs(r.dsxz[edge] - r.dsxz[middle]), 1e-3 * std::abs(r.dsxz[middle]));
}

}  // namespace

#include "config/config_error.hpp"
#include "integrate/simulation.hpp"

namespace {

TEST(PeriodicY, SlidingBlockStaysInvariantAlongY) {
    tribosph::config::Config c;
    c.model.slider_um = {5.13, 6.84, 2.565};      // 6 x 8 x 3 cells of 0.855 um
    c.model.substrate_um = {10.26, 6.84, 2.565};  // 12 x 8 x 3
    c.model.periodic_y = true;
    tribosph::integrate::Simulation sim(c);
    for (int n = 0; n < 20; ++n) sim.step();
    const auto& s = sim.state();
    const auto& t = sim.tags();
    // Particles of one x-z column differ only by their y: every field must agree along y.
    double worst = 0, scale = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t j = 0; j < s.size(); ++j) {
            if (t.body[i] != t.body[j] || std::abs(t.x0[i] - t.x0[j]) > 1e-12 ||
                std::abs(t.z0[i] - t.z0[j]) > 1e-12)
                continue;
            scale =
                std::max(scale, std::abs(s.vx[i] - 100.0 * (t.body[i] == particles::Body::slider)));
            worst = std::max({worst, std::abs(s.vx[i] - s.vx[j]), std::abs(s.vz[i] - s.vz[j])});
        }
    EXPECT_GT(scale, 0.0);
    EXPECT_LT(worst, 1e-6 * scale) << "largest difference along y " << worst << " m/s of " << scale;
}

TEST(PeriodicY, UnequalWidthsOrANarrowPeriodAreBadInput) {
    tribosph::config::Config c;
    c.model.periodic_y = true;
    c.model.slider_um = {17.1, 8.55, 8.55};
    EXPECT_THROW(tribosph::integrate::Simulation{c}, tribosph::config::ConfigError);
    c.model.slider_um = {2.565, 2.565, 2.565};
    c.model.substrate_um = {5.13, 2.565, 2.565};  // 3 cells wide: below twice the list radius
    EXPECT_THROW(tribosph::integrate::Simulation{c}, tribosph::config::ConfigError);
}

}  // namespace
