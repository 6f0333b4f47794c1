// Domain decomposition on 1 to 4 ranks (run under mpirun by ctest), as x slabs and as x-y grids:
// every particle owned exactly once, the halo complete and up to date, migration conserving
// particles, the model built rank by rank equal to the one-rank model, and a decomposed
// Simulation giving the serial run's state to round-off (also with a periodic y cut in y, and on a
// periodic track in x).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <ostream>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "config/config.hpp"
#include "integrate/simulation.hpp"
#include "parallel/communicator.hpp"
#include "parallel/decomposition.hpp"
#include "parallel/grid_choice.hpp"
#include "whole_model.hpp"

namespace tribosph::parallel {
namespace {

using particles::Body;

/// Two bodies on unit lattices: a 12 x 4 x 3 substrate and a `slider_nx` x 4 x 2 slider above it.
model::CgModel blocks_model(long slider_nx) {
    model::CgModel cg;
    cg.a_cg_m = cg.substrate.a_cg_m = cg.slider.a_cg_m = 1.0;
    cg.substrate.cells = {12, 4, 3};
    cg.slider.cells = {slider_nx, 4, 2};
    return cg;
}

/// The particles of blocks_model, all of them or those of one rank's cells.
struct Blocks {
    std::vector<double> x, y, z, value;
    std::vector<std::uint32_t> gid;
    std::vector<std::uint8_t> owned;
    std::vector<Body> body;

    /// The whole model, or the particles that `cuts` give to `rank`.
    Blocks(const model::CgModel& cg, const GridCuts* cuts = nullptr, int rank = 0) {
        auto add = [&](const model::BodyModel& lat, double z0, Body b) {
            const auto& n = lat.cells;
            for (int k = 0; k < n[2]; ++k)
                for (int j = 0; j < n[1]; ++j)
                    for (int i = 0; i < n[0]; ++i) {
                        const auto g = static_cast<std::uint32_t>(gid_count++);
                        const double xr = i + 0.5 - 0.5 * n[0], yr = j + 0.5 - 0.5 * n[1];
                        if (cuts && cuts->owner(b, xr, yr) != rank) continue;
                        gid.push_back(g);
                        x.push_back(i + 0.5), y.push_back(j + 0.5), z.push_back(z0 + k);
                        body.push_back(b);
                        owned.push_back(1);
                        value.push_back(-1.0);
                    }
        };
        add(cg.substrate, 0.5, Body::substrate);
        add(cg.slider, 3.5, Body::slider);
    }
    LocalParticles view() {
        LocalParticles p;
        p.fields.add(x), p.fields.add(y), p.fields.add(z), p.fields.add(value);
        p.fields.add(gid), p.fields.add(owned), p.fields.add(body);
        p.halo = p.fields;  // ghosts take every field here
        p.gid = &gid, p.owned = &owned, p.body = &body;
        p.x = &x, p.y = &y, p.z = &z;
        return p;
    }

  private:
    std::size_t gid_count = 0;
};

/// The blocks split over the ranks of MPI_COMM_WORLD as parallel.decomposition = `mode` cuts
/// them: `b` holds this rank's part.
struct Split {
    Communicator comm = Communicator::world();
    const model::CgModel cg;
    const GridCuts cuts;
    const Blocks whole;
    Blocks b;
    Decomposition d;
    LocalParticles v;

    Split(const std::string& mode, long slider_nx = 6)
        : cg(blocks_model(slider_nx)),
          cuts(cg, choose_grid(cg, comm.size(), 1.5, mode, {})),
          whole(cg),
          b(cg, &cuts, comm.rank()),
          d(comm, cuts, false, {}),
          v(b.view()) {}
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

class Decomposition : public ::testing::TestWithParam<std::string> {};

TEST_P(Decomposition, EveryParticleIsOwnedExactlyOnce) {
    Split s(GetParam());
    s.expect_each_owned_once();
    // 12 and 6 x planes, 4 y planes per body for at most 4 ranks: no rank is empty.
    EXPECT_GT(s.b.gid.size(), 0u);
    const GridShape shape = s.cuts.shape(Body::substrate);
    EXPECT_EQ(shape.px * shape.py, s.comm.size());
    if (GetParam() == "slabs_x") EXPECT_EQ(shape.py, 1);
    if (GetParam() == "grid_xy" && s.comm.size() > 1) EXPECT_GE(shape.py, 2);
}

TEST_P(Decomposition, HaloHoldsEveryNeighbourAndGhostsFollowTheirOwners) {
    Split s(GetParam());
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

TEST_P(Decomposition, MigrationConservesParticlesAndFollowsTheCuts) {
    Split s(GetParam());
    auto& b = s.b;
    s.d.build_halo(s.v, 1.5);
    // Squeeze the substrate towards x = 0 and y = 0 (not a rigid shift): its particles change
    // blocks, in x and in y.
    for (std::size_t i = 0; i < b.x.size(); ++i)
        if (b.body[i] == Body::substrate)
            b.x[i] = 0.25 * b.x[i] * b.x[i], b.y[i] = std::pow(b.y[i], 4) / 64.0;
    s.d.redistribute(s.v, 1.5);
    s.expect_each_owned_once();
    if (s.comm.size() > 1) EXPECT_GT(s.comm.sum(static_cast<std::uint64_t>(s.d.arrivals())), 0u);
    // Each owned particle is where the cuts (in its body's frame) put it.
    std::vector<double> sums(6, 0.0);
    for (std::size_t i = 0; i < b.x.size(); ++i)
        if (b.owned[i]) {
            const auto k = static_cast<std::size_t>(b.body[i]);
            sums[k] += b.x[i], sums[2 + k] += b.y[i], sums[4 + k] += 1.0;
        }
    s.comm.sum(sums);
    for (std::size_t i = 0; i < b.x.size(); ++i) {
        if (!b.owned[i]) continue;
        const auto k = static_cast<std::size_t>(b.body[i]);
        EXPECT_EQ(s.cuts.owner(b.body[i], b.x[i] - sums[k] / sums[4 + k],
                               b.y[i] - sums[2 + k] / sums[4 + k]),
                  s.comm.rank());
    }
    s.expect_ghosts_follow_owners();
}

TEST_P(Decomposition, RanksWithoutParticlesOfABodyStillTakePart) {
    // One slider plane in x (8 particles): cut along x, all but one rank hold none of it.
    Split s(GetParam(), 1);
    s.d.build_halo(s.v, 1.5);
    s.expect_each_owned_once();
    double sliders = 0;  // owned here
    for (std::size_t i = 0; i < s.b.gid.size(); ++i)
        if (s.b.owned[i] && s.b.body[i] == Body::slider) sliders += 1.0;
    EXPECT_EQ(s.comm.sum(sliders), 8.0);                                          // 1 x 4 x 2
    if (s.cuts.shape(Body::slider).py == 1) EXPECT_EQ(s.comm.max(sliders), 8.0);  // on one rank
    s.expect_ghosts_follow_owners();
    s.d.redistribute(s.v, 1.5);
    s.expect_each_owned_once();
}

INSTANTIATE_TEST_SUITE_P(Modes, Decomposition, ::testing::Values("slabs_x", "grid_xy", "auto"));

/// A decomposition and which axes are periodic.
struct Cut {
    const char* mode;
    bool periodic_y;
    bool periodic_x = false;
};

std::ostream& operator<<(std::ostream& out, const Cut& c) {
    return out << c.mode << (c.periodic_y ? ", periodic y" : "")
               << (c.periodic_x ? ", periodic x" : "");
}

/// 2 000 particles (N_l = 6000; both bodies 10 columns wide), one thread, cut as `cut`.
config::Config small_model(const Cut& cut) {
    config::Config c;
    c.model.n_l = 6000;
    c.model.periodic_y = cut.periodic_y;
    c.model.periodic_x = cut.periodic_x;
    c.run.threads = 1;
    c.parallel.decomposition = cut.mode;
    return c;
}

/// Expects each value of `field` within 1e-10 of the largest magnitude of `scale_of` to its
/// reference (exactly when that is 0) (a pair across a rank boundary is computed on both ranks,
/// each adding its own side, a pair within a rank once, by Newton's third law: the sums near a
/// boundary run in another order than on one rank, so the fields agree to round-off, not bit for
/// bit).
template <class Field, class Scale>
void expect_close(const char* name, std::size_t n, Field field, Scale scale_of) {
    double scale = 0, worst = 0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < n; ++i) {
        scale = std::max(scale, std::abs(scale_of(i)));
        const auto [value, reference] = field(i);
        const double d = std::abs(value - reference);
        if (d > worst) worst = d, at = i;
    }
    EXPECT_LE(worst, 1e-10 * scale) << name << ": particle " << at;
    if (scale > 0)
        std::printf("[ mpi ] %s: max deviation %.3e of its scale\n", name, worst / scale);
    else
        std::printf("[ mpi ] %s: zero everywhere, deviation %.3e\n", name, worst);
}

class DecomposedSimulation : public ::testing::TestWithParam<Cut> {};

TEST_P(DecomposedSimulation, BuildsTheOneRankModelRankByRank) {
    const config::Config c = small_model(GetParam());
    const auto comm = Communicator::world();
    integrate::Simulation serial(c, Communicator::serial()), split(c, comm);
    // Each rank holds its share and its halo (below: no more ghosts than estimated).
    const std::size_t n = serial.state().size();
    const auto& d = split.decomposition();
    EXPECT_EQ(split.state().size(), d.owned_count() + d.ghost_count());
    if (comm.size() > 1) EXPECT_LT(d.owned_count(), n);
    EXPECT_EQ(comm.sum(static_cast<std::uint64_t>(d.owned_count())), n);
    // The ghosts are those the grid choice estimated: exactly for slabs (no corners), no more
    // for a grid (the halo's corners are round); the list radius 3.05 h0 spans 3 planes.
    const auto& cg = serial.cg();
    const GridCuts& cuts = split.decomposition().cuts();
    const auto halo = static_cast<long>(std::floor(3.05 * cg.h0_max_m / cg.a_cg_m));
    EXPECT_EQ(halo, 3);
    const PeriodicAxes box{GetParam().periodic_x, GetParam().periodic_y};
    const auto estimate =
        static_cast<std::uint64_t>(estimated_ghosts(cg.substrate, cuts.shape(Body::substrate), halo,
                                                    body_periodicity(cg, Body::substrate, box)) +
                                   estimated_ghosts(cg.slider, cuts.shape(Body::slider), halo,
                                                    body_periodicity(cg, Body::slider, box)));
    const std::uint64_t ghosts = comm.sum(static_cast<std::uint64_t>(d.ghost_count()));
    if (std::string(GetParam().mode) == "slabs_x") EXPECT_EQ(ghosts, estimate);
    EXPECT_LE(ghosts, estimate);
    if (comm.size() > 1) EXPECT_GT(ghosts, estimate / 2);
    EXPECT_EQ(split.contacts(), serial.contacts());
    EXPECT_EQ(split.dt(), serial.dt());
    const auto& s = serial.state();
    const auto& t = serial.tags();
    const auto& st = split.state();
    const auto& tt = split.tags();
    EXPECT_EQ(whole(comm, tt, st.x), s.x);
    EXPECT_EQ(whole(comm, tt, st.y), s.y);
    EXPECT_EQ(whole(comm, tt, st.z), s.z);
    EXPECT_EQ(whole(comm, tt, st.vx), s.vx);
    EXPECT_EQ(whole(comm, tt, st.rho), s.rho);
    EXPECT_EQ(whole(comm, tt, st.u), s.u);
    EXPECT_EQ(whole(comm, tt, tt.mass), t.mass);
    EXPECT_EQ(whole(comm, tt, tt.x0), t.x0);
    EXPECT_EQ(whole(comm, tt, tt.y0), t.y0);
    EXPECT_EQ(whole(comm, tt, tt.z0), t.z0);
    EXPECT_EQ(whole(comm, tt, tt.body), t.body);
    EXPECT_EQ(whole(comm, tt, tt.layer), t.layer);
    EXPECT_EQ(whole(comm, tt, tt.fixed), t.fixed);
    EXPECT_EQ(whole_list(comm, tt, tt.slider_bottom), t.slider_bottom);
    EXPECT_EQ(whole_list(comm, tt, tt.substrate_top), t.substrate_top);
    EXPECT_EQ(whole_list(comm, tt, tt.slider_top), t.slider_top);
    // The first rates to round-off (see expect_close); the interface forces bit for bit.
    const auto& r = serial.rates();
    const auto& rs = split.rates();
    for (auto [name, field, reference] :
         {std::tuple("ax", &rs.ax, &r.ax), std::tuple("az", &rs.az, &r.az),
          std::tuple("drho", &rs.drho, &r.drho)}) {
        const auto values = whole(comm, tt, *field);
        ASSERT_EQ(values.size(), n) << name;
        expect_close(
            name, n, [&](std::size_t i) { return std::pair(values[i], (*reference)[i]); },
            [&](std::size_t i) { return (*reference)[i]; });
    }
    EXPECT_EQ(whole(comm, tt, rs.fz_int), r.fz_int);
}

TEST_P(DecomposedSimulation, GivesTheSerialStateToRoundOff) {
    // 30 steps with a list rebuild forced by a small skin.
    config::Config c = small_model(GetParam());
    c.neighbors.skin_h = 1e-5;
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
    const auto o_serial = serial.observe(), o_split = split.observe();
    EXPECT_NEAR(o_split.F_fri, o_serial.F_fri, 1e-12 * std::abs(o_serial.F_nor));
    EXPECT_NEAR(o_split.kinetic, o_serial.kinetic, 1e-12 * o_serial.kinetic);
    EXPECT_EQ(split.contacts(), serial.contacts());
    const auto& s = serial.state();
    const auto& t = serial.tags();
    const std::size_t n = s.size();
    const auto& tt = split.tags();
    const auto x = whole(comm, tt, split.state().x), vz = whole(comm, tt, split.state().vz);
    const auto rho = whole(comm, tt, split.state().rho), sxz = whole(comm, tt, split.state().sxz);
    const auto u = whole(comm, tt, split.state().u);
    ASSERT_EQ(x.size(), n);
    // The positions to their displacement, the density to its change.
    expect_close(
        "x", n, [&](std::size_t i) { return std::pair(x[i], s.x[i]); },
        [&](std::size_t i) { return s.x[i] - t.x0[i]; });
    expect_close(
        "vz", n, [&](std::size_t i) { return std::pair(vz[i], s.vz[i]); },
        [&](std::size_t i) { return s.vz[i]; });
    expect_close(
        "rho", n, [&](std::size_t i) { return std::pair(rho[i], s.rho[i]); },
        [&](std::size_t i) { return s.rho[i] - start.rho[i]; });
    expect_close(
        "sxz", n, [&](std::size_t i) { return std::pair(sxz[i], s.sxz[i]); },
        [&](std::size_t i) { return s.sxz[i]; });
    expect_close(
        "u", n, [&](std::size_t i) { return std::pair(u[i], s.u[i]); },
        [&](std::size_t i) { return s.u[i] - start.u[i]; });
}

INSTANTIATE_TEST_SUITE_P(Cuts, DecomposedSimulation,
                         ::testing::Values(Cut{"slabs_x", false}, Cut{"grid_xy", false},
                                           Cut{"slabs_x", true}, Cut{"grid_xy", true},
                                           Cut{"slabs_x", false, true},
                                           Cut{"grid_xy", true, true}));

}  // namespace
}  // namespace tribosph::parallel
