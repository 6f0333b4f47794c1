// Parallel output on 1 to 4 ranks (run under mpirun by ctest): every rank writes its own rows of
// one HDF5 file (io::Hdf5File::write_rows through MPI-IO) and the file holds each row at its
// global id whatever the rows per write; an output error on some ranks is thrown on every rank,
// the lowest failing rank's; a checkpoint, a snapshot and the state CSV written by a decomposed
// Simulation holding the one-rank Simulation's state are those the one rank writes: the same
// values in every dataset and attribute, the same checksum, the same CSV text.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/config_writer.hpp"
#include "integrate/simulation.hpp"
#include "integrate/simulation_checkpoint.hpp"
#include "io/checkpoint.hpp"
#include "io/file_output.hpp"
#include "io/hdf5_file.hpp"
#include "io/output_error.hpp"
#include "io/snapshot_layout.hpp"
#include "io/snapshot_writer.hpp"
#include "io/state_dump.hpp"
#include "parallel/communicator.hpp"

namespace tribosph::io {
namespace {

namespace fs = std::filesystem;
using parallel::Communicator;

/// A directory that every rank sees (rank 0 names and creates it), removed at the end.
struct SharedDir {
    Communicator comm = Communicator::world();
    fs::path dir;
    SharedDir() {
        const std::string name =
            "tribosph_pio_" + std::to_string(::getpid()) + "_" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
        dir = fs::temp_directory_path() / comm.broadcast_from(name, comm.is_root());
        if (comm.is_root()) fs::create_directories(dir);
        comm.barrier();
    }
    ~SharedDir() {
        comm.barrier();
        std::error_code ec;
        if (comm.is_root()) fs::remove_all(dir, ec);
    }
    fs::path operator/(const std::string& name) const { return dir / name; }
};

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

TEST(ParallelIo, EveryRanksRowsLandAtTheirGlobalIds) {
    const auto comm = Communicator::world();
    SharedDir tmp;
    // 1000 rows dealt to the ranks in runs of 1 to 6 (the same deal on every rank); each rank
    // holds its own and, as ghosts, the rows next to them of other ranks, all sorted by id.
    constexpr std::uint32_t n = 1000;
    std::mt19937 rng(7);
    std::vector<int> owner(n);
    for (std::uint32_t g = 0; g < n;) {
        const int r = static_cast<int>(rng() % static_cast<unsigned>(comm.size()));
        for (std::uint32_t run = 1 + rng() % 6; run > 0 && g < n; --run) owner[g++] = r;
    }
    std::vector<std::uint32_t> gid;
    std::vector<std::uint8_t> owned;
    for (std::uint32_t g = 0; g < n; ++g) {
        const bool mine = owner[g] == comm.rank();
        const bool near =
            (g > 0 && owner[g - 1] == comm.rank()) || (g + 1 < n && owner[g + 1] == comm.rank());
        if (mine || near) gid.push_back(g), owned.push_back(mine ? 1 : 0);
    }
    for (const std::size_t per_write : {std::size_t{3}, std::size_t{64}, std::size_t{1} << 16}) {
        const fs::path file = tmp / ("rows_" + std::to_string(per_write) + ".h5");
        {
            const Hdf5File::OwnedRows rows(comm, gid, owned, per_write);
            EXPECT_EQ(rows.total(), n);
            Hdf5File h5 = Hdf5File::create(file, comm);
            h5.write_attribute("/", "n", static_cast<std::uint64_t>(n));
            h5.write_rows<double>("scalar", rows, 1, [&](std::size_t i, double* row) {
                *row = owned[i] ? 10.0 * gid[i] : -1.0;
            });
            h5.write_rows<double>("vector", rows, 3, [&](std::size_t i, double* row) {
                row[0] = gid[i], row[1] = -1.0 * gid[i], row[2] = comm.rank();
            });
            h5.write_rows<std::int32_t>("int32", rows, 1, [&](std::size_t i, std::int32_t* row) {
                *row = -static_cast<std::int32_t>(gid[i]);
            });
            h5.close();
        }
        comm.barrier();
        const Hdf5File h5 = Hdf5File::open_read_only(file);
        EXPECT_EQ(h5.read_attribute<std::uint64_t>("/", "n"), n);
        const auto scalar = h5.read_dataset<double>("scalar");
        const auto vector = h5.read_dataset<double>("vector");
        const auto int32 = h5.read_dataset<std::int32_t>("int32");
        ASSERT_EQ(scalar.size(), n);
        for (std::uint32_t g = 0; g < n; ++g) {
            ASSERT_EQ(scalar[g], 10.0 * g) << g << ", " << per_write << " rows per write";
            ASSERT_EQ(vector[3 * g], g);
            ASSERT_EQ(vector[3 * g + 1], -1.0 * g);
            ASSERT_EQ(vector[3 * g + 2], owner[g]);
            ASSERT_EQ(int32[g], -static_cast<std::int32_t>(g));
        }
    }
}

TEST(ParallelIo, AnOutputErrorOnSomeRanksIsTheLowestOnesOnEveryRank) {
    const auto comm = Communicator::world();
    const int last = comm.size() - 1;
    // The last rank fails, and the middle one (rank 1 of 3 or 4) too.
    const bool fails = comm.rank() == last || (comm.size() > 2 && comm.rank() == 1);
    const int lowest = comm.size() > 2 ? 1 : last;
    try {
        write_on_every_rank(comm, [&] {
            if (fails)
                throw OutputError("file" + std::to_string(comm.rank()), "do it",
                                  "reason " + std::to_string(comm.rank()));
        });
        ADD_FAILURE() << "no error on rank " << comm.rank();
    } catch (const OutputError& e) {
        const std::string r = std::to_string(lowest);
        EXPECT_EQ(std::string(e.what()), "file" + r + ": cannot do it: reason " + r);
        EXPECT_EQ(e.file(), "file" + r);
    }
    EXPECT_NO_THROW(write_on_every_rank(comm, [] {}));
}

/// 2 000 particles (N_l = 6000), one thread, after 12 steps with a list rebuild (a small skin)
/// from a thermal-like velocity field: the one-rank Simulation, and one cut over the ranks that
/// holds the same state. (A decomposed run agrees with one rank to round-off only, Newton's
/// third law summing pairs across a boundary in another order; to compare the files bit for bit
/// the split one takes the one-rank state, through the one-rank checkpoint `one.h5` in `dir`,
/// each rank its own rows as a restart does.)
struct TwoRuns {
    config::Config config;
    Communicator comm = Communicator::world();
    integrate::Simulation serial, split;
    analysis::EnergyLedger::Saved ledger;  // the same for both (their sums differ in rounding)

    static config::Config small_model() {
        config::Config c;
        c.model.n_l = 6000;
        c.run.threads = 1;
        c.neighbors.skin_h = 1e-5;
        return c;
    }
    explicit TwoRuns(const SharedDir& dir)
        : config(small_model()), serial(config, Communicator::serial()), split(config, comm) {
        particles::ParticleState start = serial.state();
        std::mt19937_64 rng(42);
        std::uniform_real_distribution<double> kick(-2.0, 2.0);
        for (std::size_t i = 0; i < start.size(); ++i)
            start.vx[i] += kick(rng), start.vy[i] += kick(rng), start.vz[i] += kick(rng);
        serial.restore(start, 0);
        for (int n = 0; n < 12; ++n) serial.step();
        ledger.work_drive = 1.25e-18, ledger.previous.F_fri = -3.5e-9;
        if (comm.is_root()) write(serial, dir / "one.h5");
        comm.barrier();
        std::vector<std::uint32_t> rows;
        for (std::size_t i = 0; i < split.tags().gid.size(); ++i)
            if (split.tags().owned[i]) rows.push_back(split.tags().gid[i]);
        read_checkpoint_rows(dir / "one.h5", rows).simulation.restore(split);
    }
    /// Writes the checkpoint of `sim` (on its ranks) to `file`.
    void write(const integrate::Simulation& sim, const fs::path& file) const {
        write_checkpoint(file,
                         {config::to_toml(config),
                          integrate::SimulationCheckpoint::view_in_place(sim), sim.tags(), ledger},
                         sim.comm());
    }
};

TEST(ParallelIo, ACheckpointOfPRanksIsTheOneRanksWithTheSameChecksum) {
    SharedDir tmp;
    const TwoRuns runs(tmp);
    EXPECT_GT(runs.serial.neighbour_rebuilds(), 1u);
    runs.write(runs.split, tmp / "split.h5");
    runs.comm.barrier();
    const Checkpoint one = read_checkpoint(tmp / "one.h5");  // both verified: the checksum
    const Checkpoint split = read_checkpoint(tmp / "split.h5");
    EXPECT_EQ(
        Hdf5File::open_read_only(tmp / "split.h5").read_attribute<std::uint64_t>("/", "checksum"),
        Hdf5File::open_read_only(tmp / "one.h5").read_attribute<std::uint64_t>("/", "checksum"));
    EXPECT_EQ(split.n_particles, one.n_particles);
    EXPECT_EQ(split.simulation.steps_done, 12);
    EXPECT_EQ(split.simulation.contacts, one.simulation.contacts);
    EXPECT_EQ(split.simulation.neighbour_builds, one.simulation.neighbour_builds);
    EXPECT_EQ(split.simulation.list_kappa_h_max, one.simulation.list_kappa_h_max);
    EXPECT_EQ(split.simulation.state.x, one.simulation.state.x);
    EXPECT_EQ(split.simulation.state.vz, one.simulation.state.vz);
    EXPECT_EQ(split.simulation.state.syz, one.simulation.state.syz);
    EXPECT_EQ(split.simulation.rates.du_visc, one.simulation.rates.du_visc);
    EXPECT_EQ(split.simulation.rates.fz_int, one.simulation.rates.fz_int);
    EXPECT_EQ(split.simulation.list_y, one.simulation.list_y);
    EXPECT_EQ(split.tags.body, one.tags.body);
    EXPECT_EQ(split.tags.layer, one.tags.layer);
    EXPECT_EQ(split.tags.fixed, one.tags.fixed);
    EXPECT_EQ(split.ledger.work_drive, runs.ledger.work_drive);
    EXPECT_EQ(split.ledger.previous.F_fri, runs.ledger.previous.F_fri);
}

TEST(ParallelIo, ASnapshotOfPRanksHoldsTheOneRanksValues) {
    SharedDir tmp;
    const TwoRuns runs(tmp);
    if (runs.comm.is_root()) SnapshotWriter(tmp / "one").write(runs.serial);
    SnapshotWriter(tmp / "split").write(runs.split);
    runs.comm.barrier();
    const std::string name = SnapshotWriter::file_name(12);
    const Hdf5File one = Hdf5File::open_read_only(tmp / "one" / name);
    const Hdf5File split = Hdf5File::open_read_only(tmp / "split" / name);
    for (const char* a : {"step", "n_particles"})
        EXPECT_EQ(split.read_attribute<std::int64_t>("/", a),
                  one.read_attribute<std::int64_t>("/", a))
            << a;
    EXPECT_EQ(split.read_attribute<double>("/", "time_s"),
              one.read_attribute<double>("/", "time_s"));
    EXPECT_EQ(split.read_dataset<double>(kSnapshotPositions),
              one.read_dataset<double>(kSnapshotPositions));
    for (const auto& f : kSnapshotFields) {
        EXPECT_EQ(split.dataset_shape(f.name), one.dataset_shape(f.name)) << f.name;
        EXPECT_EQ(split.read_dataset<double>(f.name), one.read_dataset<double>(f.name)) << f.name;
    }
    EXPECT_EQ(read_text(tmp / "split" / "snapshots.xdmf"),
              read_text(tmp / "one" / "snapshots.xdmf"));
}

TEST(ParallelIo, TheLastGoodStateCsvOfPRanksIsTheOneRanksText) {
    SharedDir tmp;
    const TwoRuns runs(tmp);
    if (runs.comm.is_root())
        write_state_csv(tmp / "one.csv", runs.serial.state(), runs.serial.tags(),
                        Communicator::serial());
    for (const std::size_t chunk : {std::size_t{7}, std::size_t{1} << 14}) {
        const fs::path file = tmp / ("split_" + std::to_string(chunk) + ".csv");
        write_state_csv(file, runs.split.state(), runs.split.tags(), runs.comm, chunk);
        runs.comm.barrier();
        EXPECT_EQ(read_text(file), read_text(tmp / "one.csv")) << chunk << " rows per chunk";
        EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
    }
}

}  // namespace
}  // namespace tribosph::io
