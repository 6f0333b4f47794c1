// Snapshots for ParaView (io/snapshot_writer.hpp): the HDF5 files, read back with the HDF5 C
// library, hold every array with the particle count and the simulation's values; the XDMF file,
// parsed minimally, references only datasets that exist with the dimensions it states, one
// grid per snapshot at its time; a restart's scan finds the series up to its step.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "integrate/simulation.hpp"
#include "io/snapshot_writer.hpp"
#include "sph/equation_of_state.hpp"

namespace tribosph {
namespace {

namespace fs = std::filesystem;

config::Config small_config() {
    config::Config c;
    c.model.slider_um = {3.42, 3.42, 3.42};
    c.model.substrate_um = {6.84, 3.42, 3.42};
    c.sph.u0_J_kg = 2e4;
    return c;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// Dimensions of dataset `name` in `file` read with the HDF5 C API; empty if absent.
std::vector<hsize_t> h5_dims(const fs::path& file, const std::string& name) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    std::vector<hsize_t> dims;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return dims;
    const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    if (d >= 0) {
        const hid_t s = H5Dget_space(d);
        dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
        H5Sget_simple_extent_dims(s, dims.data(), nullptr);
        H5Sclose(s);
        H5Dclose(d);
    }
    H5Fclose(f);
    return dims;
}

std::vector<double> h5_doubles(const fs::path& file, const std::string& name) {
    std::size_t n = 1;
    for (const hsize_t d : h5_dims(file, name)) n *= d;
    std::vector<double> out(n);
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0) << name;
    H5Dclose(d);
    H5Fclose(f);
    return out;
}

double h5_time(const fs::path& file) {
    double t = NAN;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t a = H5Aopen_by_name(f, "/", "time_s", H5P_DEFAULT, H5P_DEFAULT);
    H5Aread(a, H5T_NATIVE_DOUBLE, &t);
    H5Aclose(a);
    H5Fclose(f);
    return t;
}

class Snapshots : public ::testing::Test {
  protected:
    void SetUp() override {
#ifdef _OPENMP
        threads_ = omp_get_max_threads();
        omp_set_num_threads(1);
#endif
        dir_ = fs::temp_directory_path() /
               ("tribosph_snap_" + std::to_string(::getpid()) + "_" +
                std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
        sim_ = std::make_unique<integrate::Simulation>(small_config());
        io::SnapshotWriter writer(dir_);
        writer.write(*sim_);
        for (int k = 0; k < 2; ++k) {
            for (int n = 0; n < 3; ++n) sim_->step();
            writer.write(*sim_);
            times_.push_back(sim_->state().time);
        }
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
#ifdef _OPENMP
        omp_set_num_threads(threads_);
#endif
    }

    int threads_ = 1;
    fs::path dir_;
    std::unique_ptr<integrate::Simulation> sim_;
    std::vector<double> times_;  ///< of steps 3 and 6
};

TEST_F(Snapshots, HdfFilesHoldEveryArrayWithTheSimulationsValues) {
    const std::size_t n = sim_->state().size();
    const fs::path last = dir_ / "snapshot_000006.h5";
    for (const char* f : {"snapshot_000000.h5", "snapshot_000003.h5", "snapshot_000006.h5"})
        ASSERT_TRUE(fs::exists(dir_ / f)) << f;
    EXPECT_EQ(h5_dims(last, "/position_m"), (std::vector<hsize_t>{n, 3}));
    for (const auto& field : io::kSnapshotFields) {
        const auto dims = h5_dims(last, std::string("/") + field.name);
        if (field.components == 1)
            EXPECT_EQ(dims, (std::vector<hsize_t>{n})) << field.name;
        else
            EXPECT_EQ(dims, (std::vector<hsize_t>{n, field.components})) << field.name;
    }
    EXPECT_EQ(h5_time(last), sim_->state().time);

    const auto& s = sim_->state();
    const auto pos = h5_doubles(last, "/position_m");
    const auto vel = h5_doubles(last, "/velocity_m_s");
    const auto rho = h5_doubles(last, "/density_kg_m3");
    const auto p = h5_doubles(last, "/pressure_Pa");
    const auto vm = h5_doubles(last, "/von_mises_Pa");
    const auto sxy = h5_doubles(last, "/S_xy_Pa");
    const auto f = h5_doubles(last, "/interface_force_N");
    const auto body = h5_doubles(last, "/body");  // int32, converted by HDF5
    const auto fixed = h5_doubles(last, "/fixed");
    for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(pos[3 * i], s.x[i]);
        ASSERT_EQ(pos[3 * i + 2], s.z[i]);
        ASSERT_EQ(vel[3 * i + 1], s.vy[i]);
        ASSERT_EQ(rho[i], s.rho[i]);
        ASSERT_EQ(sxy[i], s.sxy[i]);
        ASSERT_EQ(
            p[i],
            sph::equation_of_state(sim_->sph_model(), sim_->tags().body[i], s.rho[i], s.u[i]).p);
        const double j2 = 0.5 * (s.sxx[i] * s.sxx[i] + s.syy[i] * s.syy[i] + s.szz[i] * s.szz[i]) +
                          s.sxy[i] * s.sxy[i] + s.sxz[i] * s.sxz[i] + s.syz[i] * s.syz[i];
        ASSERT_NEAR(vm[i], std::sqrt(3.0 * j2), 1e-12 * (std::sqrt(3.0 * j2) + 1e-30));
        ASSERT_EQ(f[3 * i], sim_->rates().fx_int[i]);
        ASSERT_EQ(body[i], sim_->tags().is_slider(i) ? 1.0 : 0.0);
        ASSERT_EQ(fixed[i], double(sim_->tags().fixed[i]));
    }
}

TEST_F(Snapshots, XdmfReferencesExistingDatasetsWithTheirDimensions) {
    const std::string xdmf = read_text(dir_ / "snapshots.xdmf");
    ASSERT_NE(xdmf.find("CollectionType=\"Temporal\""), std::string::npos);

    // One uniform grid per snapshot, with its time and a Polyvertex topology over all particles.
    const std::regex grid(
        R"re(<Grid Name="step_(\d+)" GridType="Uniform">\s*<Time Value="([^"]+)"/>\s*)re"
        R"re(<Topology TopologyType="Polyvertex" NumberOfElements="(\d+)")re");
    std::vector<long> steps;
    std::vector<double> times;
    for (auto it = std::sregex_iterator(xdmf.begin(), xdmf.end(), grid);
         it != std::sregex_iterator(); ++it) {
        steps.push_back(std::stol((*it)[1].str()));
        times.push_back(std::stod((*it)[2].str()));
        EXPECT_EQ(std::stoul((*it)[3].str()), sim_->state().size());
    }
    EXPECT_EQ(steps, (std::vector<long>{0, 3, 6}));
    ASSERT_EQ(times.size(), 3u);
    EXPECT_EQ(times[0], 0.0);
    EXPECT_EQ(times[1], times_[0]);  // written with 17 significant digits: exact
    EXPECT_EQ(times[2], times_[1]);

    // Every DataItem names FILE:/DATASET that exists with the stated dimensions.
    const std::regex item(
        R"re(<DataItem Dimensions="([\d ]+)"[^>]*Format="HDF">([^:<]+):([^<]+)</DataItem>)re");
    std::size_t count = 0;
    for (auto it = std::sregex_iterator(xdmf.begin(), xdmf.end(), item);
         it != std::sregex_iterator(); ++it) {
        std::vector<hsize_t> stated;
        std::istringstream dims((*it)[1].str());
        for (hsize_t d; dims >> d;) stated.push_back(d);
        const fs::path file = dir_ / (*it)[2].str();
        EXPECT_EQ(h5_dims(file, (*it)[3].str()), stated) << (*it)[2] << ":" << (*it)[3];
        ++count;
    }
    EXPECT_EQ(count, 3 * (1 + std::size(io::kSnapshotFields)));
}

TEST_F(Snapshots, ScanFindsTheSeriesUpToAStep) {
    std::vector<fs::path> later;
    const auto entries = io::SnapshotWriter::scan(dir_, 4, later);
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].step, 0);
    EXPECT_EQ(entries[1].step, 3);
    EXPECT_EQ(entries[1].time_s, times_[0]);
    EXPECT_EQ(entries[1].n_particles, sim_->state().size());
    ASSERT_EQ(later.size(), 1u);
    EXPECT_EQ(later[0].filename(), "snapshot_000006.h5");
    EXPECT_FALSE(fs::exists(dir_ / "snapshot_000006.h5.tmp"));
    later.clear();
    EXPECT_TRUE(io::SnapshotWriter::scan(dir_ / "absent", 10, later).empty());
}

TEST(PeriodicSnapshots, HoldPositionsInTheBoxImageCountsAndTheUnwrappedPositions) {
    // A 4-cell slider on an 8-cell periodic track, moved on by 1.25 track lengths: its
    // particles lie one or two periods beyond the box, unwrapped.
    config::Config c = small_config();
    c.model.periodic_x = true;
    c.model.substrate_um[0] = 6.84;
    c.model.slider_um[0] = 3.42;
    integrate::Simulation sim(c);
    const double track = c.model.substrate_um[0] * 1e-6;
    particles::ParticleState moved = sim.state();
    for (std::size_t i = 0; i < moved.size(); ++i)
        if (sim.tags().is_slider(i)) moved.x[i] += 1.25 * track;
    sim.restore(moved, 0);
    const fs::path dir =
        fs::temp_directory_path() / ("tribosph_periodic_snap_" + std::to_string(::getpid()));
    io::SnapshotWriter(dir).write(sim);
    const fs::path file = dir / "snapshot_000000.h5";
    const std::size_t n = sim.state().size();
    const auto pos = h5_doubles(file, "/position_m");
    const auto images = h5_doubles(file, "/image_count");  // int32, converted by HDF5
    const auto unwrapped = h5_doubles(file, "/unwrapped_position_m");
    ASSERT_EQ(h5_dims(file, "/image_count"), (std::vector<hsize_t>{n, 3}));
    std::size_t beyond = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double x = sim.state().x[i];
        ASSERT_EQ(unwrapped[3 * i], x);
        ASSERT_GE(pos[3 * i], 0.0);
        ASSERT_LE(pos[3 * i], track);
        ASSERT_NEAR(pos[3 * i] + images[3 * i] * track, x, 1e-12 * track);
        ASSERT_EQ(pos[3 * i + 1], sim.state().y[i]);  // y is not periodic here
        ASSERT_EQ(images[3 * i + 1], 0.0);
        beyond += images[3 * i] >= 1.0;
    }
    EXPECT_EQ(beyond, static_cast<std::size_t>(sim.cg().slider.count()));
    // The XDMF index offers both geometries, the image counts as an attribute of each.
    const std::string xdmf = read_text(dir / "snapshots.xdmf");
    EXPECT_NE(xdmf.find("<Grid Name=\"particles\""), std::string::npos);
    EXPECT_NE(xdmf.find("<Grid Name=\"particles_unwrapped\""), std::string::npos);
    EXPECT_NE(xdmf.find("snapshot_000000.h5:/unwrapped_position_m"), std::string::npos);
    EXPECT_NE(xdmf.find("<Attribute Name=\"image_count\""), std::string::npos);
    // A restart reads the series back as periodic.
    std::vector<fs::path> later;
    const auto entries = io::SnapshotWriter::scan(dir, 0, later);
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_TRUE(entries[0].periodic);
    std::error_code ec;
    fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace tribosph
