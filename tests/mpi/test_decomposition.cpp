// Domain decomposition on 1, 2 or 3 ranks (run under mpirun by ctest): every particle owned
// exactly once, the halo complete and up to date, migration conserving particles, and a
// decomposed Simulation giving the serial run's state to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

#include "config/config.hpp"
#include "integrate/simulation.hpp"
#include "parallel/communicator.hpp"
#include "parallel/decomposition.hpp"

namespace tribosph::parallel {
namespace {

using particles::Body;

/// Two bodies on unit lattices: a 12 x 4 x 3 substrate and a `slider_nx` x 4 x 2 slider above
/// it, every rank holding all of them at first.
struct Blocks {
    std::vector<double> x, y, z, value;
    std::vector<std::uint32_t> gid;
    std::vector<std::uint8_t> owned;
    std::vector<Body> body;

    explicit Blocks(int slider_nx = 6) {
        auto add = [&](int nx, int ny, int nz, double z0, Body b) {
            for (int k = 0; k < nz; ++k)
                for (int j = 0; j < ny; ++j)
                    for (int i = 0; i < nx; ++i) {
                        gid.push_back(static_cast<std::uint32_t>(x.size()));
                        x.push_back(i + 0.5), y.push_back(j + 0.5), z.push_back(z0 + k);
                        body.push_back(b);
                        owned.push_back(1);
                        value.push_back(-1.0);
                    }
        };
        add(12, 4, 3, 0.5, Body::substrate);
        add(slider_nx, 4, 2, 3.5, Body::slider);
    }
    LocalParticles view() {
        LocalParticles p;
        p.fields.add(x), p.fields.add(y), p.fields.add(z), p.fields.add(value);
        p.fields.add(gid), p.fields.add(owned), p.fields.add(body);
        p.gid = &gid, p.owned = &owned, p.body = &body;
        p.x = &x, p.y = &y, p.z = &z;
        return p;
    }
};

/// The blocks split over the ranks of MPI_COMM_WORLD: `b` keeps this rank's part of `whole`.
struct Split {
    Communicator comm = Communicator::world();
    const Blocks whole;
    Blocks b;
    Decomposition d;
    LocalParticles v;

    explicit Split(int slider_nx = 6)
        : whole(slider_nx),
          b(slider_nx),
          d(comm, SlabCuts::balanced(whole.x, whole.body, comm.size()), false, {}),
          v(b.view()) {
        d.keep_owned(v);
    }
    Split(const Split&) = delete;
    Split& operator=(const Split&) = delete;

    /// Every gid owned by exactly one rank.
    void expect_each_owned_once() const {
        std::vector<double> mine;
        for (std::size_t i = 0; i < b.gid.size(); ++i)
            if (b.owned[i]) mine.push_back(b.gid[i]);
        std::vector<double> all = comm.all_gather(mine);
        std::sort(all.begin(), all.end());
        ASSERT_EQ(all.size(), whole.x.size());
        for (std::size_t k = 0; k < all.size(); ++k) EXPECT_EQ(all[k], static_cast<double>(k));
    }

    /// Owners set a field; after update_ghosts every ghost holds its owner's value.
    void expect_ghosts_follow_owners() {
        for (std::size_t i = 0; i < b.gid.size(); ++i)
            b.value[i] = b.owned[i] ? 10.0 * b.gid[i] : -7;
        FieldSet values;
        values.add(b.value);
        d.update_ghosts(values);
        for (std::size_t i = 0; i < b.gid.size(); ++i) EXPECT_EQ(b.value[i], 10.0 * b.gid[i]);
    }
};

TEST(Decomposition, EveryParticleIsOwnedExactlyOnce) {
    Split s;
    s.expect_each_owned_once();
    // 12 and 6 x planes per body for at most 3 ranks: no rank is empty.
    EXPECT_GT(s.d.owned_count(), 0u);
    EXPECT_EQ(s.comm.sum(static_cast<std::uint64_t>(s.d.owned_count())), s.whole.x.size());
}

TEST(Decomposition, HaloHoldsEveryNeighbourAndGhostsFollowTheirOwners) {
    Split s;
    const auto &b = s.b, &whole = s.whole;
    const double radius = 1.5;
    s.d.build_halo(s.v, radius);
    s.expect_each_owned_once();
    ASSERT_TRUE(std::is_sorted(b.gid.begin(), b.gid.end()));
    EXPECT_EQ(s.d.owned_count() + s.d.ghost_count(), b.gid.size());
    if (s.comm.size() > 1) EXPECT_GT(s.comm.sum(static_cast<std::uint64_t>(s.d.ghost_count())), 0u);

    // Every particle of the same body within the radius of an owned one is held here.
    for (std::size_t i = 0; i < b.gid.size(); ++i) {
        if (!b.owned[i]) continue;
        for (std::size_t j = 0; j < whole.x.size(); ++j) {
            const double dx = b.x[i] - whole.x[j], dy = b.y[i] - whole.y[j],
                         dz = b.z[i] - whole.z[j];
            if (whole.body[j] != b.body[i] || dx * dx + dy * dy + dz * dz > radius * radius)
                continue;
            EXPECT_TRUE(std::binary_search(b.gid.begin(), b.gid.end(), whole.gid[j]))
                << "rank " << s.comm.rank() << " lacks neighbour " << j << " of " << b.gid[i];
        }
    }
    s.expect_ghosts_follow_owners();
}

TEST(Decomposition, MigrationConservesParticlesAndFollowsTheCuts) {
    Split s;
    auto& b = s.b;
    s.d.build_halo(s.v, 1.5);
    // Squeeze the substrate towards x = 0 (not a rigid shift): its particles change slabs.
    for (std::size_t i = 0; i < b.x.size(); ++i)
        if (b.body[i] == Body::substrate) b.x[i] = 0.25 * b.x[i] * b.x[i];
    s.d.redistribute(s.v, 1.5);
    s.expect_each_owned_once();
    if (s.comm.size() > 1) EXPECT_GT(s.comm.sum(static_cast<std::uint64_t>(s.d.arrivals())), 0u);
    // Each owned particle is where the cuts (in its body's frame) put it.
    std::vector<double> sums(4, 0.0);
    for (std::size_t i = 0; i < b.x.size(); ++i)
        if (b.owned[i]) {
            sums[static_cast<std::size_t>(b.body[i])] += b.x[i];
            sums[2 + static_cast<std::size_t>(b.body[i])] += 1.0;
        }
    s.comm.sum(sums);
    const SlabCuts cuts = SlabCuts::balanced(s.whole.x, s.whole.body, s.comm.size());
    for (std::size_t i = 0; i < b.x.size(); ++i) {
        if (!b.owned[i]) continue;
        const auto k = static_cast<std::size_t>(b.body[i]);
        EXPECT_EQ(cuts.owner(b.body[i], b.x[i] - sums[k] / sums[2 + k]), s.comm.rank());
    }
    s.expect_ghosts_follow_owners();
}

TEST(Decomposition, RanksWithoutParticlesOfABodyStillTakePart) {
    // One slider plane (8 particles): on 2 or 3 ranks all but one hold none of the slider.
    Split s(1);
    s.d.build_halo(s.v, 1.5);
    s.expect_each_owned_once();
    double sliders = 0;  // owned here
    for (std::size_t i = 0; i < s.b.gid.size(); ++i)
        if (s.b.owned[i] && s.b.body[i] == Body::slider) sliders += 1.0;
    EXPECT_EQ(s.comm.sum(sliders), 8.0);  // 1 x 4 x 2
    EXPECT_EQ(s.comm.max(sliders), 8.0);  // all on one rank
    s.expect_ghosts_follow_owners();
    s.d.redistribute(s.v, 1.5);
    s.expect_each_owned_once();
}

TEST(DecomposedSimulation, GivesTheSerialStateToRoundOff) {
    // 2 000 particles (N_l = 6000), 30 steps with a list rebuild forced by a small skin. A pair
    // across a rank boundary is computed on both ranks (each adding its own side) and a pair
    // within a rank once (Newton's third law), so the sums near a boundary run in another
    // order than on one rank: the fields agree to round-off, not bit for bit (issue 13).
    config::Config c;
    c.model.n_l = 6000;
    c.neighbors.skin_h = 1e-5;
    c.run.threads = 1;
    const auto comm = Communicator::world();
    integrate::Simulation serial(c, Communicator::serial()), split(c, comm);
    // A thermal-like velocity field (the same on every rank) so that particles move relative
    // to their bodies and the lists, and the decomposition with them, are rebuilt.
    particles::ParticleState start = serial.state();
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> kick(-2.0, 2.0);
    for (std::size_t i = 0; i < start.size(); ++i)
        start.vx[i] += kick(rng), start.vy[i] += kick(rng), start.vz[i] += kick(rng);
    serial.restore(start, 0);
    split.restore(start, 0);
    for (int n = 0; n < 30; ++n) serial.step(), split.step();
    EXPECT_GT(split.neighbour_rebuilds(), 1u);
    EXPECT_EQ(serial.neighbour_rebuilds(), split.neighbour_rebuilds());
    const auto whole = split.gathered_state();
    const auto o_serial = serial.observe(), o_split = split.observe();
    EXPECT_NEAR(o_split.F_fri, o_serial.F_fri, 1e-12 * std::abs(o_serial.F_nor));
    EXPECT_NEAR(o_split.kinetic, o_serial.kinetic, 1e-12 * o_serial.kinetic);
    EXPECT_EQ(split.contacts(), serial.contacts());
    if (!comm.is_root()) return;
    const auto& s = serial.state();
    const auto& t = serial.tags();
    ASSERT_EQ(whole.size(), s.size());
    // Each field within 1e-10 of its largest magnitude (the positions: of the displacement).
    auto expect_close = [&](const char* name, auto field, auto reference) {
        double scale = 0, worst = 0;
        std::size_t at = 0;
        for (std::size_t i = 0; i < s.size(); ++i) {
            scale = std::max(scale, std::abs(reference(i)));
            const double d = std::abs(field(whole, i) - field(s, i));
            if (d > worst) worst = d, at = i;
        }
        EXPECT_GT(scale, 0.0) << name;
        EXPECT_LE(worst, 1e-10 * scale) << name << ": particle " << at;
        std::printf("[ mpi ] %s: max deviation %.3e of its scale\n", name, worst / scale);
    };
    expect_close(
        "x", [](const auto& f, std::size_t i) { return f.x[i]; },
        [&](std::size_t i) { return s.x[i] - t.x0[i]; });
    expect_close(
        "vz", [](const auto& f, std::size_t i) { return f.vz[i]; },
        [&](std::size_t i) { return s.vz[i]; });
    expect_close(
        "rho", [](const auto& f, std::size_t i) { return f.rho[i]; },
        [&](std::size_t i) { return s.rho[i]; });
    expect_close(
        "sxz", [](const auto& f, std::size_t i) { return f.sxz[i]; },
        [&](std::size_t i) { return s.sxz[i]; });
    expect_close(
        "u", [](const auto& f, std::size_t i) { return f.u[i]; },
        [&](std::size_t i) { return s.u[i]; });
}

}  // namespace
}  // namespace tribosph::parallel
