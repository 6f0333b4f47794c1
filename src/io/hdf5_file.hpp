#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tribosph::io {

/// A thin owner of one HDF5 file (C API) with the few operations tribosph's checkpoints and
/// snapshots need: groups, one- or two-dimensional datasets of numbers, and scalar attributes
/// (numbers or text) on the root or a group. Object paths are HDF5 paths ("/state/x"). Every
/// failure throws naming the file and the object: io::OutputError with the system's reason
/// (from HDF5's error stack) when writing, std::runtime_error when reading; HDF5's own error
/// printing is switched off. Every write operation passes io::injected_write_fault ("create",
/// the object's path, "OBJECT@ATTRIBUTE", "close"). Element types: double, std::int32_t,
/// std::uint8_t (datasets); double, std::int64_t, std::uint64_t, std::string (attributes).
class Hdf5File {
  public:
    /// Creates (or truncates) `path` for writing.
    static Hdf5File create(const std::filesystem::path& path);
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

    /// Writes a rows × cols dataset (1-D if cols == 1) from row-major `data`.
    template <class T>
    void write_dataset(const std::string& path, const T* data, std::size_t rows,
                       std::size_t cols = 1);
    template <class T>
    void write_dataset(const std::string& path, const std::vector<T>& data) {
        write_dataset(path, data.data(), data.size(), 1);
    }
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

    const std::filesystem::path& path() const { return path_; }

  private:
    Hdf5File(std::filesystem::path path, std::int64_t id) : path_(std::move(path)), id_(id) {}
    [[noreturn]] void fail(const std::string& what) const;
    /// Throws OutputError(what) if the fault hook fails the operation `label`.
    void check_write(const std::string& label, const std::string& what) const;
    [[noreturn]] void fail_write(const std::string& what) const;

    std::filesystem::path path_;
    std::int64_t id_ = -1;  ///< hid_t
};

}  // namespace tribosph::io
