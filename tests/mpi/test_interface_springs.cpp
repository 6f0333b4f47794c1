// The interface springs (12) on 1 to 4 ranks (run under mpirun by ctest): each rank holds its own
// particles of the two layers and gathers only what it needs of the others', and every owned
// particle's interface force, and the contact count, are the serial ones bit for bit, for any
// slider position and any split of the layers over the ranks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "forces/interface_springs.hpp"
#include "parallel/communicator.hpp"

namespace tribosph::forces {
namespace {

using parallel::Communicator;

/// A perturbed 24 x 6 substrate top layer (z ≈ 0) and an 8 x 6 slider bottom layer (z ≈ 1)
/// shifted by `shift` in x, on a unit lattice, with smoothing lengths of 1.4 to 1.9: several
/// partners per particle, so the summation order matters.
struct Interface {
    particles::ParticleState s;
    particles::ParticleTags t;
    particles::DerivedFields d;

    explicit Interface(double shift) {
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> jitter(-0.2, 0.2), h(1.4, 1.9);
        auto layer = [&](int nx, double x0, double z0, particles::Body body) {
            for (int j = 0; j < 6; ++j)
                for (int i = 0; i < nx; ++i) {
                    s.x.push_back(x0 + i + jitter(rng));
                    s.y.push_back(0.5 + j + jitter(rng));
                    s.z.push_back(z0 + jitter(rng));
                    d.h.push_back(h(rng));
                    t.body.push_back(body);
                }
        };
        layer(24, 0.5, 0.0, particles::Body::substrate);
        layer(8, 0.5 + shift, 1.0, particles::Body::slider);
        t.gid.resize(s.x.size());
        for (std::size_t i = 0; i < s.x.size(); ++i) t.gid[i] = static_cast<std::uint32_t>(i);
    }

    /// Keeps the particles `owner` gives this rank, listed as owned members of their layer.
    template <class Owner>
    void keep(int rank, Owner&& owner) {
        particles::ParticleState ks;
        particles::ParticleTags kt;
        particles::DerivedFields kd;
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            if (owner(i) != rank) continue;
            const auto k = static_cast<std::uint32_t>(ks.x.size());
            ks.x.push_back(s.x[i]), ks.y.push_back(s.y[i]), ks.z.push_back(s.z[i]);
            kd.h.push_back(d.h[i]);
            kt.gid.push_back(t.gid[i]);
            kt.body.push_back(t.body[i]);
            (t.body[i] == particles::Body::slider ? kt.slider_bottom : kt.substrate_top)
                .push_back(k);
        }
        s = ks, t = kt, d = kd;
    }

    /// The interface forces by global id (0 where this rank does not own the particle).
    std::vector<double> forces(const ForceModel& m, std::size_t n, const Communicator& comm,
                               std::size_t& contacts) {
        particles::Rates r;
        r.fx_int.assign(s.x.size(), 0.0), r.fy_int = r.fx_int, r.fz_int = r.fx_int;
        InterfaceSprings springs;
        contacts = springs.apply(m, s, t, d, r, comm);
        std::vector<double> by_gid(3 * n, 0.0);
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            by_gid[3 * t.gid[i]] = r.fx_int[i];
            by_gid[3 * t.gid[i] + 1] = r.fy_int[i];
            by_gid[3 * t.gid[i] + 2] = r.fz_int[i];
        }
        return by_gid;
    }
};

ForceModel model(bool periodic) {
    ForceModel m = ForceModel::from(DriveParams{}, InterfaceParams{}, LoadParams{}, 1.0, 1.0);
    if (periodic) m.periodic.length[1] = 6.0;
    return m;
}

/// Splits the layers over the ranks as `owner` does, and compares with the serial forces.
template <class Owner>
void expect_serial_forces(double shift, bool periodic, Owner&& owner) {
    const auto comm = Communicator::world();
    const ForceModel m = model(periodic);
    Interface whole(shift), split(shift);
    const std::size_t n = whole.s.x.size();
    for (std::size_t i = 0; i < n; ++i)
        (whole.t.body[i] == particles::Body::slider ? whole.t.slider_bottom : whole.t.substrate_top)
            .push_back(static_cast<std::uint32_t>(i));
    split.keep(comm.rank(), [&](std::size_t i) { return owner(split, i); });
    std::size_t serial_contacts = 0, split_contacts = 0;
    const std::vector<double> serial = whole.forces(m, n, Communicator::serial(), serial_contacts);
    std::vector<double> mine = split.forces(m, n, comm, split_contacts);
    EXPECT_GT(serial_contacts, n / 2);
    EXPECT_EQ(split_contacts, serial_contacts);
    comm.sum(mine);  // each particle's force from its one owner (+ 0.0 elsewhere: exact)
    for (std::size_t k = 0; k < serial.size(); ++k)
        ASSERT_EQ(mine[k], serial[k])
            << "particle " << k / 3 << " component " << k % 3 << " shift " << shift;
}

TEST(InterfaceSpringsOnRanks, SlabsGiveTheSerialForcesAtEverySliderPosition) {
    const int ranks = Communicator::world().size();
    for (const bool periodic : {false, true})
        for (const double shift : {0.0, 3.3, 7.7, 15.1}) {
            // The substrate cut along x, the slider along y: a rank's two layers lie apart.
            expect_serial_forces(shift, periodic, [&](const Interface& w, std::size_t i) {
                return w.t.body[i] == particles::Body::slider
                           ? std::min(ranks - 1, static_cast<int>(w.s.y[i] / 6.0 * ranks))
                           : std::min(ranks - 1, static_cast<int>(w.s.x[i] / 24.0 * ranks));
            });
        }
}

TEST(InterfaceSpringsOnRanks, ScatteredOwnersGiveTheSerialForces) {
    const int ranks = Communicator::world().size();
    expect_serial_forces(5.0, false, [&](const Interface& w, std::size_t i) {
        return static_cast<int>((w.t.gid[i] * 2654435761u) % static_cast<unsigned>(ranks));
    });
}

}  // namespace
}  // namespace tribosph::forces
