// Checkpoints (io/checkpoint.hpp, integrate/simulation_checkpoint.hpp): every field survives the
// HDF5 round trip bit for bit; a simulation restored from a checkpoint continues bit-identically
// (and re-evaluating the rates instead would not: the rates must be stored); a damaged byte in
// any dataset, in the stored configuration, a truncated, foreign or missing file are refused
// with io::InputError naming the file; a subset of rows reads what the whole file holds for them,
// and the streaming checksum verification finds damage whatever its chunk size.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "config/config_writer.hpp"
#include "integrate/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_file.hpp"
#include "io/input_error.hpp"
#include "io/output_error.hpp"
#include "single_thread.hpp"

namespace tribosph {
namespace {

namespace fs = std::filesystem;

/// 192 particles (4×4×4 slider on 8×4×4 substrate, N_l = 3000) with all forces of the reference
/// case, some pressure (u0) so that particles move, and a skin so small that the Verlet list is
/// rebuilt every few steps. One OpenMP thread: the model is tiny.
config::Config small_config() {
    config::Config c;
    c.model.slider_um = {3.42, 3.42, 3.42};
    c.model.substrate_um = {6.84, 3.42, 3.42};
    c.sph.u0_J_kg = 2e4;
    c.neighbors.skin_h = 1e-8;
    c.run.threads = 1;
    return c;
}

using tribosph::testing_support::SingleThread;

struct TempFile {
    fs::path dir;
    TempFile() {
        dir = fs::temp_directory_path() /
              ("tribosph_ckpt_" + std::to_string(::getpid()) + "_" +
               std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
        fs::create_directories(dir);
    }
    ~TempFile() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    fs::path operator/(const std::string& name) const { return dir / name; }
};

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void write_bytes(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

/// Steps `sim` to `step`, advancing `ledger` as the run loop does.
void advance(integrate::Simulation& sim, analysis::EnergyLedger& ledger, long step) {
    while (sim.steps_done() < step) {
        sim.step();
        ledger.advance(sim.observe(), sim.dt());
    }
}

/// Writes the checkpoint of `sim` (one rank: its arrays are the whole model) and `ledger`.
void write(const fs::path& file, const config::Config& config, const integrate::Simulation& sim,
           const analysis::EnergyLedger& ledger) {
    io::write_checkpoint(
        file, {config::to_toml(config), integrate::SimulationCheckpoint::view_in_place(sim),
               sim.tags(), ledger.save()});
}

/// Every evolved field, bit for bit.
void expect_same_state(const particles::ParticleState& a, const particles::ParticleState& b) {
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.z, b.z);
    EXPECT_EQ(a.vx, b.vx);
    EXPECT_EQ(a.vy, b.vy);
    EXPECT_EQ(a.vz, b.vz);
    EXPECT_EQ(a.rho, b.rho);
    EXPECT_EQ(a.u, b.u);
    EXPECT_EQ(a.sxx, b.sxx);
    EXPECT_EQ(a.syy, b.syy);
    EXPECT_EQ(a.szz, b.szz);
    EXPECT_EQ(a.sxy, b.sxy);
    EXPECT_EQ(a.sxz, b.sxz);
    EXPECT_EQ(a.syz, b.syz);
}

class CheckpointFile : public ::testing::Test {
  protected:
    void SetUp() override {
        sim_ = std::make_unique<integrate::Simulation>(config_);
        ledger_.start(sim_->observe());
        advance(*sim_, ledger_, 7);
        file_ = tmp_ / "checkpoint.h5";
        write(file_, config_, *sim_, ledger_);
    }

    SingleThread single_;
    config::Config config_ = small_config();
    std::unique_ptr<integrate::Simulation> sim_;
    analysis::EnergyLedger ledger_;
    TempFile tmp_;
    fs::path file_;
};

TEST_F(CheckpointFile, RoundTripKeepsEveryFieldBitForBit) {
    const io::Checkpoint c = io::read_checkpoint(file_);
    const auto expected = integrate::SimulationCheckpoint::view_in_place(*sim_);
    EXPECT_FALSE(fs::exists(file_.string() + ".tmp"));
    EXPECT_EQ(c.config_toml, config::to_toml(config_));
    EXPECT_EQ(c.simulation.steps_done, 7);
    EXPECT_EQ(c.simulation.dt, sim_->dt());
    expect_same_state(c.simulation.state, sim_->state());
    const auto& r = c.simulation.rates;
    const auto& e = sim_->rates();
    EXPECT_EQ(r.drho, e.drho);
    EXPECT_EQ(r.du, e.du);
    EXPECT_EQ(r.du_visc, e.du_visc);
    EXPECT_EQ(r.ax, e.ax);
    EXPECT_EQ(r.ay, e.ay);
    EXPECT_EQ(r.az, e.az);
    EXPECT_EQ(r.dsxx, e.dsxx);
    EXPECT_EQ(r.dsyz, e.dsyz);
    EXPECT_EQ(r.fx_int, e.fx_int);
    EXPECT_EQ(r.fz_int, e.fz_int);
    EXPECT_EQ(c.simulation.contacts, sim_->contacts());
    EXPECT_EQ(c.simulation.list_x, expected.list_x);
    EXPECT_EQ(c.simulation.list_kappa_h_max, expected.list_kappa_h_max);
    EXPECT_EQ(c.simulation.neighbour_builds, sim_->neighbour_rebuilds());
    EXPECT_EQ(c.tags.mass, sim_->tags().mass);
    EXPECT_EQ(c.tags.x0, sim_->tags().x0);
    EXPECT_EQ(c.tags.body, sim_->tags().body);
    EXPECT_EQ(c.tags.layer, sim_->tags().layer);
    EXPECT_EQ(c.tags.fixed, sim_->tags().fixed);
    EXPECT_EQ(c.ledger.work_drive, ledger_.work_drive());
    EXPECT_EQ(c.ledger.heat_viscosity, ledger_.heat_viscosity());
    EXPECT_EQ(c.ledger.previous.power_interface, ledger_.save().previous.power_interface);
}

TEST_F(CheckpointFile, RestoredSimulationContinuesBitIdentically) {
    analysis::EnergyLedger ledger = ledger_;
    advance(*sim_, ledger_, 20);
    ASSERT_GT(sim_->neighbour_rebuilds(), 3u) << "the test should cross Verlet-list rebuilds";

    const io::Checkpoint c = io::read_checkpoint(file_);
    integrate::Simulation restored(config_);
    c.simulation.restore(restored);
    ledger.restore(c.ledger);
    advance(restored, ledger, 20);
    expect_same_state(restored.state(), sim_->state());
    EXPECT_EQ(restored.rates().ax, sim_->rates().ax);
    EXPECT_EQ(restored.contacts(), sim_->contacts());
    EXPECT_EQ(restored.neighbour_rebuilds(), sim_->neighbour_rebuilds());
    EXPECT_EQ(ledger.work_drive(), ledger_.work_drive());
    EXPECT_EQ(ledger.work_interface(), ledger_.work_interface());
    EXPECT_EQ(ledger.heat_viscosity(), ledger_.heat_viscosity());

    // The control: the state alone, with the rates re-evaluated there, does not continue the run.
    integrate::Simulation from_state(config_);
    from_state.restore(c.simulation.state, c.simulation.steps_done);
    for (long n = 7; n < 20; ++n) from_state.step();
    EXPECT_NE(from_state.state().x, sim_->state().x);
}

TEST_F(CheckpointFile, DamageInAnyDatasetIsDetected) {
    std::vector<std::string> datasets;
    for (const char* group : {"state", "rates", "tags", "neighbors"})
        for (const char* name :
             {"x",       "y",    "z",      "vx",     "vy",      "vz",      "rho",    "u",
              "sxx",     "syy",  "szz",    "sxy",    "sxz",     "syz",     "drho",   "du",
              "du_visc", "ax",   "ay",     "az",     "dsxx",    "dsyy",    "dszz",   "dsxy",
              "dsxz",    "dsyz", "fx_int", "fy_int", "fz_int",  "mass",    "x0",     "y0",
              "z0",      "body", "layer",  "fixed",  "x_build", "y_build", "z_build"}) {
            const std::string path = std::string("/") + group + "/" + name;
            if (io::Hdf5File::open_read_only(file_).exists(path)) datasets.push_back(path);
        }
    ASSERT_EQ(datasets.size(), 14u + 15u + 7u + 3u);

    const std::string good = read_bytes(file_);
    for (const auto& path : datasets) {
        const auto shape = io::Hdf5File::open_read_only(file_).dataset_shape(path);
        const auto offset = io::Hdf5File::open_read_only(file_).dataset_offset(path);
        std::string bad = good;
        const std::size_t at = offset + shape[0] / 2;
        bad[at] = static_cast<char>(bad[at] ^ 0x01);
        write_bytes(file_, bad);
        try {
            io::read_checkpoint(file_);
            ADD_FAILURE() << "damage in " << path << " not detected";
        } catch (const io::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("checksum mismatch"), std::string::npos)
                << e.what();
            EXPECT_NE(std::string(e.what()).find(file_.string()), std::string::npos) << e.what();
        }
    }

    // The configuration text is an attribute (in the file's metadata): damage there is caught too.
    std::string bad = good;
    const std::size_t at = bad.find("shear_modulus_GPa");
    ASSERT_NE(at, std::string::npos);
    bad[at] = 'S';
    write_bytes(file_, bad);
    EXPECT_THROW(io::read_checkpoint(file_), io::InputError);
}

TEST_F(CheckpointFile, RowsReadAreTheWholeCheckpointsRows) {
    const io::Checkpoint whole = io::read_checkpoint(file_);
    const std::size_t n = whole.simulation.state.size();
    ASSERT_EQ(whole.n_particles, n);
    std::vector<std::uint32_t> rows;  // a run, then scattered rows, the last one included
    for (std::uint32_t g = 10; g < 40; ++g) rows.push_back(g);
    for (auto g = static_cast<std::uint32_t>(57); g < n; g += 7) rows.push_back(g);
    if (rows.back() != n - 1) rows.push_back(static_cast<std::uint32_t>(n - 1));
    const io::Checkpoint part = io::read_checkpoint_rows(file_, rows);
    EXPECT_EQ(part.n_particles, n);
    EXPECT_EQ(part.config_toml, whole.config_toml);
    EXPECT_EQ(part.simulation.steps_done, whole.simulation.steps_done);
    EXPECT_EQ(part.simulation.state.time, whole.simulation.state.time);
    EXPECT_EQ(part.simulation.list_kappa_h_max, whole.simulation.list_kappa_h_max);
    EXPECT_EQ(part.ledger.work_drive, whole.ledger.work_drive);
    auto pick = [&](const auto& all) {
        std::remove_cvref_t<decltype(all)> picked;
        for (const std::uint32_t g : rows) picked.push_back(all[g]);
        return picked;
    };
    EXPECT_EQ(part.simulation.state.x, pick(whole.simulation.state.x));
    EXPECT_EQ(part.simulation.state.syz, pick(whole.simulation.state.syz));
    EXPECT_EQ(part.simulation.rates.du_visc, pick(whole.simulation.rates.du_visc));
    EXPECT_EQ(part.simulation.rates.fz_int, pick(whole.simulation.rates.fz_int));
    EXPECT_EQ(part.simulation.list_z, pick(whole.simulation.list_z));
    EXPECT_EQ(part.tags.x0, pick(whole.tags.x0));
    EXPECT_EQ(part.tags.body, pick(whole.tags.body));
    EXPECT_EQ(part.tags.layer, pick(whole.tags.layer));
    EXPECT_EQ(part.tags.fixed, pick(whole.tags.fixed));

    const io::Checkpoint none = io::read_checkpoint_rows(file_, {});
    EXPECT_EQ(none.n_particles, n);
    EXPECT_EQ(none.simulation.steps_done, whole.simulation.steps_done);
    EXPECT_TRUE(none.simulation.state.x.empty());
    EXPECT_THROW(io::read_checkpoint_rows(file_, {3, 2}), io::InputError);
    EXPECT_THROW(io::read_checkpoint_rows(file_, {static_cast<std::uint32_t>(n)}), io::InputError);
}

TEST_F(CheckpointFile, StreamingVerificationReadsAnyChunkSize) {
    for (const std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{1} << 20})
        EXPECT_NO_THROW(io::verify_checkpoint(file_, chunk)) << chunk;
    // A damaged byte in the last chunk of 7 rows of a dataset is found.
    const std::string good = read_bytes(file_);
    const auto offset = io::Hdf5File::open_read_only(file_).dataset_offset("/rates/az");
    std::string bad = good;
    const std::size_t at = offset + 8 * (sim_->state().size() - 1) + 3;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    write_bytes(file_, bad);
    try {
        io::verify_checkpoint(file_, 7);
        ADD_FAILURE() << "damage in the last row not detected";
    } catch (const io::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("checksum mismatch"), std::string::npos) << e.what();
    }
}

TEST_F(CheckpointFile, TruncatedForeignOrMissingFilesAreRefused) {
    const std::string good = read_bytes(file_);
    for (const std::string& bytes : {good.substr(0, good.size() / 2), good.substr(0, 100),
                                     std::string("[material]\n"), std::string()}) {
        write_bytes(file_, bytes);
        try {
            io::read_checkpoint(file_);
            ADD_FAILURE() << "a file of " << bytes.size() << " bytes was accepted";
        } catch (const io::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(file_.string()), std::string::npos) << e.what();
        }
    }
    {  // an HDF5 file that is not a checkpoint
        io::Hdf5File h5 = io::Hdf5File::create(file_);
        h5.write_attribute("/", "x", 1.0);
        h5.close();
    }
    EXPECT_THROW(io::read_checkpoint(file_), io::InputError);
    EXPECT_THROW(io::read_checkpoint(tmp_ / "no_such.h5"), io::InputError);
}

TEST_F(CheckpointFile, AnOlderOrNewerFormatVersionIsRefusedByName) {
    // Version 3 lacks the energy guard's reference, version 2 the row checksums of version 3;
    // version 4 (without the staggered step's start bracket) is read: tests/app/test_restart.cpp.
    for (const std::int64_t version : {3, 6}) {
        {
            io::Hdf5File h5 = io::Hdf5File::create(file_);
            h5.write_attribute<std::string>("/", "format", "tribosph checkpoint");
            h5.write_attribute("/", "format_version", version);
            h5.close();
        }
        try {
            io::read_checkpoint(file_);
            ADD_FAILURE() << "a version-" << version << " checkpoint was accepted";
        } catch (const io::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(file_.string() + ": checkpoint format version " +
                                                 std::to_string(version) +
                                                 ", this tribosph reads versions 4 to 5"),
                      std::string::npos)
                << e.what();
        }
        EXPECT_THROW(io::verify_checkpoint(file_), io::InputError);
    }
}

TEST_F(CheckpointFile, FailedWriteLeavesNoTemporary) {
    const fs::path missing_dir = tmp_ / "no_such_dir" / "checkpoint.h5";
    EXPECT_THROW(write(missing_dir, config_, *sim_, ledger_), io::OutputError);
    EXPECT_FALSE(fs::exists(missing_dir.string() + ".tmp"));
    // Writing over an existing checkpoint replaces it whole.
    advance(*sim_, ledger_, 9);
    write(file_, config_, *sim_, ledger_);
    EXPECT_EQ(io::read_checkpoint(file_).simulation.steps_done, 9);
    EXPECT_FALSE(fs::exists(file_.string() + ".tmp"));
}

}  // namespace
}  // namespace tribosph
