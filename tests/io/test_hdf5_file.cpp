// Per-particle datasets (io/hdf5_file.hpp, Hdf5File::write_rows) on one rank: the owned rows
// of a rank's particles, ghosts besides them, land at their global ids, whatever the number of
// rows per write (one window or many, the last one partly filled), for scalars and 3-vectors of
// each element type; global ids out of order or beyond the rows are refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "io/hdf5_file.hpp"

namespace tribosph::io {
namespace {

namespace fs = std::filesystem;

struct TempDir {
    fs::path dir = fs::temp_directory_path() /
                   ("tribosph_h5_" + std::to_string(::getpid()) + "_" +
                    std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    TempDir() { fs::create_directories(dir); }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

/// 11 owned particles (global ids 0 to 10) and 4 ghosts, all sorted by global id as a rank
/// keeps them: on one rank a ghost's id can only be beyond the rows (in a split model it is
/// another rank's row, tests/mpi/test_parallel_io.cpp), so the ghosts come last.
struct Particles {
    std::vector<std::uint32_t> gid = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 20, 21, 22, 23};
    std::vector<std::uint8_t> owned = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0};
    /// A value per local particle: 100 × its global id + 0.5 for owned ones, -1 for ghosts.
    double value(std::size_t i) const { return owned[i] ? 100.0 * gid[i] + 0.5 : -1.0; }
};

TEST(Hdf5File, WriteRowsPutsEachOwnedRowAtItsGlobalId) {
    const Particles p;
    const auto comm = parallel::Communicator::serial();
    for (const std::size_t per_write :
         {std::size_t{1}, std::size_t{4}, std::size_t{11}, std::size_t{1} << 16}) {
        TempDir tmp;
        const fs::path file = tmp.dir / "rows.h5";
        {
            const Hdf5File::OwnedRows rows(comm, p.gid, p.owned, per_write);
            EXPECT_EQ(rows.total(), 11u);
            Hdf5File h5 = Hdf5File::create(file, comm);
            h5.write_rows<double>("scalar", rows, 1,
                                  [&](std::size_t i, double* row) { *row = p.value(i); });
            h5.write_rows<double>("vector", rows, 3, [&](std::size_t i, double* row) {
                row[0] = p.value(i), row[1] = -p.value(i), row[2] = 2 * p.value(i);
            });
            h5.write_rows<std::int32_t>("int32", rows, 1, [&](std::size_t i, std::int32_t* row) {
                *row = -static_cast<std::int32_t>(p.gid[i]);
            });
            h5.write_rows<std::uint8_t>("uint8", rows, 1, [&](std::size_t i, std::uint8_t* row) {
                *row = static_cast<std::uint8_t>(p.gid[i] % 2);
            });
            h5.close();
        }
        const Hdf5File h5 = Hdf5File::open_read_only(file);
        EXPECT_EQ(h5.dataset_shape("vector"), (std::vector<std::size_t>{11, 3}));
        const auto scalar = h5.read_dataset<double>("scalar");
        const auto vector = h5.read_dataset<double>("vector");
        const auto int32 = h5.read_dataset<std::int32_t>("int32");
        const auto uint8 = h5.read_dataset<std::uint8_t>("uint8");
        ASSERT_EQ(scalar.size(), 11u) << per_write;
        for (std::size_t g = 0; g < 11; ++g) {
            EXPECT_EQ(scalar[g], 100.0 * g + 0.5) << per_write;
            EXPECT_EQ(vector[3 * g], 100.0 * g + 0.5);
            EXPECT_EQ(vector[3 * g + 1], -(100.0 * g + 0.5));
            EXPECT_EQ(vector[3 * g + 2], 2 * (100.0 * g + 0.5));
            EXPECT_EQ(int32[g], -static_cast<std::int32_t>(g));
            EXPECT_EQ(uint8[g], g % 2);
        }
    }
}

TEST(Hdf5File, OwnedRowsRefuseIdsOutOfOrderOrBeyondTheRows) {
    const auto comm = parallel::Communicator::serial();
    const std::vector<std::uint8_t> owned = {1, 1, 1};
    for (const std::vector<std::uint32_t>& gid :
         {std::vector<std::uint32_t>{0, 2, 1}, std::vector<std::uint32_t>{0, 1, 3},
          std::vector<std::uint32_t>{0, 1, 1}})
        EXPECT_THROW(Hdf5File::OwnedRows(comm, gid, owned, 2), std::logic_error);
    const std::vector<std::uint32_t> two = {0, 1};
    EXPECT_THROW(Hdf5File::OwnedRows(comm, two, owned), std::logic_error);
}

}  // namespace
}  // namespace tribosph::io
