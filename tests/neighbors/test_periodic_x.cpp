// Periodic track along x (model.periodic_x): positions stay unwrapped, so a cluster may lie any
// number of periods away from the box [0, L_x); the neighbour list must still find every pair by
// its minimum image (with slabs that wrap around the track), and the SPH pair sums must not
// change when a particle is moved by L_x or sits at another place along x.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cluster_list_check.hpp"
#include "lattice_block.hpp"
#include "neighbors/verlet_list.hpp"
#include "sph/sph_model.hpp"
#include "sph/sph_rates.hpp"

namespace {

using namespace tribosph;

constexpr double a = 1e-6;

TEST(PeriodicX, MinimumImageImageCountAndBox) {
    const particles::PeriodicBox p{{10.0, 0.0, 0.0}};
    EXPECT_DOUBLE_EQ(p.dx(9.0), -1.0);
    EXPECT_DOUBLE_EQ(p.dx(-29.5), 0.5);
    EXPECT_DOUBLE_EQ(p.dy(9.0), 9.0);
    EXPECT_EQ(p.image(0, 25.0), 2);
    EXPECT_EQ(p.image(0, -0.5), -1);
    EXPECT_EQ(p.image(0, 3.0), 0);
    EXPECT_DOUBLE_EQ(p.in_box(0, 25.0), 5.0);
    EXPECT_DOUBLE_EQ(p.in_box(0, -0.5), 9.5);
    EXPECT_EQ(p.image(1, 25.0), 0);  // y is not periodic here
    EXPECT_DOUBLE_EQ(p.in_box(1, 25.0), 25.0);
}

/// An nx × 6 × 4 block in 2 × 2 × 2 clusters, its particles jittered by up to 0.05 a, and each
/// cluster moved by −1, 0 or +2 periods L_x = nx a: unwrapped positions far outside the box.
test::LatticeBlock scattered_block(int nx) {
    test::LatticeBlock b = test::lattice_block(nx, 6, 4, a, true);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> jitter(-0.05 * a, 0.05 * a);
    const double period = nx * a;
    for (std::size_t i = 0; i < b.state.size(); ++i) {
        const double shift[3] = {-period, 0.0, 2.0 * period};
        b.state.x[i] += shift[(i / 8) % 3] + jitter(rng);
        b.state.y[i] += jitter(rng);
        b.state.z[i] += jitter(rng);
    }
    return b;
}

class PeriodicXList : public ::testing::TestWithParam<int> {};

// nx = 8: two slabs (the pairs across the boundary between slab 1 and slab 0); nx = 24: six
// slabs that wrap, the first after the last.
INSTANTIATE_TEST_SUITE_P(TrackLengths, PeriodicXList, ::testing::Values(8, 24));

TEST_P(PeriodicXList, MatchesBruteForceMinimumImage) {
    const int nx = GetParam();
    test::LatticeBlock b = scattered_block(nx);
    const particles::PeriodicBox periodic{{nx * a, 0.0, 0.0}};
    const double radius = 2.5 * a;  // < L_x / 2
    neighbors::VerletList list;
    list.build(b.state, b.tags, radius - 0.1 * a, 0.1 * a, false, periodic);
    if (nx == 24) {
        EXPECT_EQ(list.slab_count(), 6u);
        EXPECT_EQ(list.next_slab(5), 0u);
    } else {
        EXPECT_EQ(list.slab_count(), 2u);
        EXPECT_EQ(list.next_slab(1), 2u);  // no wrap: slab 1 is the last
    }
    test::expect_list_is_brute_force(b.state, b.tags, list, radius, false, periodic);
}

sph::SphModel model_with(double period) {
    sph::SphModel m = sph::SphModel::from(sph::SphParams{}, 52.5, 7.86);
    m.periodic.length[0] = period;
    return m;
}

struct PairSums {
    particles::Rates rates;
    std::size_t entries = 0;
};

/// The SPH rates of `b` with its own list (radius κ h_max + 0.05 a).
PairSums pair_sums(const sph::SphModel& m, const test::LatticeBlock& b) {
    particles::DerivedFields d;
    PairSums out;
    d.resize(b.state.size());
    out.rates.resize(b.state.size());
    sph::update_derived_fields(m, b.state, b.tags, d);
    const double h_max = *std::max_element(d.h.begin(), d.h.end());
    neighbors::VerletList list;
    list.build(b.state, b.tags, m.kappa * h_max, 0.05 * a, false, m.periodic);
    sph::compute_sph_rates(m, b.state, b.tags, d, list, out.rates);
    out.entries = list.total_entries();
    return out;
}

/// The largest difference of the rates of `x` and `y` over the scale of `y`'s (≥ 0).
double worst_relative(const particles::Rates& x, const particles::Rates& y) {
    double scale = 0, worst = 0;
    for (auto f : {&particles::Rates::ax, &particles::Rates::ay, &particles::Rates::az,
                   &particles::Rates::du, &particles::Rates::drho, &particles::Rates::dsxz})
        for (std::size_t i = 0; i < (y.*f).size(); ++i) {
            scale = std::max(scale, std::abs((y.*f)[i]));
            worst = std::max(worst, std::abs((x.*f)[i] - (y.*f)[i]));
        }
    return scale > 0 ? worst / scale : 1.0;
}

TEST(PeriodicX, PairSumsOfAParticleAtZeroEqualThoseMovedByTheTrackLength) {
    constexpr int nx = 12;  // L_x = 12 a; h = 1.2 a, cutoff 3.6 a < L_x / 2
    const sph::SphModel m = model_with(nx * a);
    test::LatticeBlock b = test::lattice_block(nx, 6, 6, a, true);
    const PairSums at_zero = pair_sums(m, b);
    // The cluster at the origin (x = ½ a and 3/2 a, at the boundary) moved by +L_x, another at
    // the far end by −2 L_x: the same neighbours, the same sums to rounding (the separations
    // of the moved ones carry the rounding of x ± L_x − L_x).
    const double period = nx * a;
    for (std::size_t i = 0; i < 8; ++i) b.state.x[i] += period;
    for (std::size_t i = 40; i < 48; ++i) b.state.x[i] -= 2.0 * period;
    ASSERT_LT(b.state.x[0], 2.0 * period);
    const PairSums moved = pair_sums(m, b);
    EXPECT_EQ(moved.entries, at_zero.entries);
    EXPECT_LT(worst_relative(moved.rates, at_zero.rates), 1e-12);
    // Without the periodic image the moved particles lose their neighbours: the sums differ.
    const sph::SphModel open = model_with(0.0);
    EXPECT_GT(worst_relative(pair_sums(open, b).rates, at_zero.rates), 1e-3);
}

TEST(PeriodicX, RatesDoNotDependOnThePositionInX) {
    constexpr int nx = 8, ny = 6, nz = 6;
    const sph::SphModel m = model_with(nx * a);
    const test::LatticeBlock b = test::lattice_block(nx, ny, nz, a);
    const particles::Rates r = pair_sums(m, b).rates;
    // Every particle of one y-z row has the same rates, whatever its x (at an end or inside).
    double scale = 0, worst = 0;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j) {
            const auto ref = static_cast<std::size_t>((k * ny + j) * nx);
            for (int i = 1; i < nx; ++i)
                for (const auto* f : {&r.ax, &r.az, &r.du, &r.dsxz, &r.drho}) {
                    scale = std::max(scale, std::abs((*f)[ref]));
                    worst = std::max(worst, std::abs((*f)[ref + i] - (*f)[ref]));
                }
        }
    EXPECT_GT(scale, 0.0);
    EXPECT_LT(worst, 1e-10 * scale) << "worst difference " << worst << " of " << scale;
}

}  // namespace
