#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "parallel/communicator.hpp"

namespace tribosph::io {

/// A thin owner of one HDF5 file (C API) with the few operations tribosph's checkpoints and
/// snapshots need: groups, one- or two-dimensional per-particle datasets of numbers, and scalar
/// attributes (numbers or text) on the root or a group. Object paths are HDF5 paths
/// ("/state/x"). Every failure throws naming the file and the object: io::OutputError with the
/// system's reason (from HDF5's error stack) when writing, std::runtime_error when reading;
/// HDF5's own error printing is switched off. Every write operation passes
/// io::injected_write_fault ("create", the object's path, "OBJECT@ATTRIBUTE", "close").
/// Element types: double, std::int32_t, std::uint8_t (datasets); double, std::int64_t,
/// std::uint64_t, std::string (attributes).
///
/// A file created for the ranks of a communicator is written by all of them together, through
/// HDF5's MPI-IO driver with several ranks: every write operation is then collective (every rank
/// calls it, in the same order, with the same arguments but for the rows each writes), and if it
/// fails on any rank it throws the same io::OutputError on every rank (write_on_every_rank), so
/// that they stop together. Reading is always one rank's own.
class Hdf5File {
  public:
    /// Creates (or truncates) `path` for writing by every rank of `comm` (collective).
    static Hdf5File create(const std::filesystem::path& path,
                           const parallel::Communicator& comm = parallel::Communicator::serial());
    /// Opens an existing file read-only.
    static Hdf5File open_read_only(const std::filesystem::path& path);

    Hdf5File(Hdf5File&& other) noexcept;
    Hdf5File& operator=(Hdf5File&&) = delete;
    Hdf5File(const Hdf5File&) = delete;
    ~Hdf5File();

    /// Flushes and closes the file, throwing if HDF5 reports an error (the destructor closes
    /// silently; after a failed write it may fail, and the file is then given up).
    void close();

    void create_group(const std::string& path);
    /// Whether a link `path` exists (each component of the path is checked).
    bool exists(const std::string& path) const;

    /// How the ranks write the per-particle datasets: each owns some particles (`owned`, of
    /// its particles sorted by global id `gid`), not contiguous in global id (the Morton order
    /// of the lattice cut into blocks), and the ranks' owned particles together are every row
    /// once (total() in all). The rows are written `rows_per_write` × ranks at a time: each
    /// rank sends the values of its owned rows in that window to the ranks that write them,
    /// rows_per_write consecutive rows each, and writes its rows as one hyperslab: one
    /// contiguous block per rank is MPI-IO's fast case, where a selection of each rank's own
    /// scattered rows (runs of a few rows in Morton order) becomes many small non-contiguous
    /// accesses. The constructor works out, once for every dataset of a file, where each
    /// received value goes (collective). The arrays must outlive it.
    class OwnedRows {
      public:
        OwnedRows(const parallel::Communicator& comm, const std::vector<std::uint32_t>& gid,
                  const std::vector<std::uint8_t>& owned,
                  std::size_t rows_per_write = std::size_t{1} << 16);
        std::size_t total() const { return total_; }

      private:
        friend class Hdf5File;
        /// The window of writes `k`: the global ids [first, end); this rank writes
        /// [first + rank · per_write_, ...) of it, at most per_write_ rows.
        std::size_t window_first(std::size_t k) const;

        const std::vector<std::uint32_t>& gid_;
        const std::vector<std::uint8_t>& owned_;
        int ranks_ = 1, rank_ = 0;
        std::size_t total_ = 0, per_write_, windows_ = 0;
        /// For each window in turn, where in this rank's rows each value received goes (from
        /// rank 0, 1, ... in turn, each in ascending global id); empty on one rank (in order).
        std::vector<std::uint32_t> place_;
    };
    /// Puts the `cols` values of local particle i into `row`.
    template <class T>
    using RowFill = std::function<void(std::size_t i, T* row)>;
    /// Writes the dataset `path` of rows.total() rows × `cols` (1-D if cols == 1), the values of
    /// each rank's owned rows from `fill` (OwnedRows). Collective.
    template <class T>
    void write_rows(const std::string& path, const OwnedRows& rows, std::size_t cols,
                    const RowFill<T>& fill);
    /// Reads a whole dataset (converted to T), row-major.
    template <class T>
    std::vector<T> read_dataset(const std::string& path) const;
    /// Dimensions of a dataset.
    std::vector<std::size_t> dataset_shape(const std::string& path) const;
    /// File address of a contiguous dataset's raw data (tests use it to damage data on purpose).
    std::uint64_t dataset_offset(const std::string& path) const;

    /// Some rows of the 1-D datasets of one length (ascending indices, each once), to read from
    /// each of them: an HDF5 point selection, made once for all (a union of the many hyperslabs
    /// of a rank's rows costs HDF5 1.10 time quadratic in their number).
    class RowSelection {
      public:
        RowSelection(std::size_t length, const std::vector<std::uint32_t>& rows);
        RowSelection(const RowSelection&) = delete;
        RowSelection& operator=(const RowSelection&) = delete;
        ~RowSelection();
        std::size_t size() const { return count_; }
        std::size_t length() const { return length_; }

      private:
        friend class Hdf5File;
        std::int64_t space_ = -1;  ///< hid_t of the file dataspace holding the selection
        std::size_t count_ = 0, length_ = 0;
    };
    /// Reads the selected rows of a 1-D dataset (converted to T), in ascending order.
    template <class T>
    std::vector<T> read_dataset_rows(const std::string& path, const RowSelection& rows) const;
    /// Reads `count` values of a 1-D dataset from row `first` on (converted to T) into `out`.
    template <class T>
    void read_dataset_slab(const std::string& path, std::size_t first, std::size_t count,
                           T* out) const;

    template <class T>
    void write_attribute(const std::string& object, const std::string& name, const T& value);
    template <class T>
    T read_attribute(const std::string& object, const std::string& name) const;
    /// Whether `object` (which must exist) has the attribute `name`.
    bool has_attribute(const std::string& object, const std::string& name) const;

    const std::filesystem::path& path() const { return path_; }

  private:
    Hdf5File(std::filesystem::path path, std::int64_t id, const parallel::Communicator& comm)
        : path_(std::move(path)), id_(id), comm_(comm) {}
    [[noreturn]] void fail(const std::string& what) const;
    /// Throws OutputError(what) if the fault hook fails the operation `label`.
    void check_write(const std::string& label, const std::string& what) const;
    [[noreturn]] void fail_write(const std::string& what) const;
    /// Runs one write operation on every rank (write_on_every_rank).
    void collectively(const std::function<void()>& write) const;
    template <class T>
    void write_attribute_here(const std::string& object, const std::string& name, const T& value);

    std::filesystem::path path_;
    std::int64_t id_ = -1;                                            ///< hid_t
    parallel::Communicator comm_ = parallel::Communicator::serial();  ///< the ranks writing it
};

}  // namespace tribosph::io
