#include "io/hdf5_file.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "io/file_output.hpp"
#include "io/output_error.hpp"
#include "io/write_fault.hpp"

#if defined(TRIBOSPH_HAVE_MPI) && !defined(H5_HAVE_PARALLEL)
#error "an MPI build needs the parallel HDF5 library (CMakeLists.txt: HDF5_PREFER_PARALLEL)"
#endif

namespace tribosph::io {
namespace {

static_assert(std::is_same_v<hid_t, std::int64_t>, "Hdf5File stores hid_t as std::int64_t");

/// Closes one HDF5 identifier with the function that matches its kind.
class Id {
  public:
    Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    ~Id() {
        if (id_ >= 0) close_(id_);
    }
    Id(const Id&) = delete;
    Id& operator=(const Id&) = delete;
    hid_t get() const { return id_; }
    bool ok() const { return id_ >= 0; }
    /// Takes `id` (closing the one held).
    void reset(hid_t id) {
        if (id_ >= 0) close_(id_);
        id_ = id;
    }
    hid_t release() { return std::exchange(id_, -1); }

  private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

/// A new file access property list for `ranks` ranks writing together: the MPI-IO driver on
/// several (tribosph's communicators are MPI_COMM_WORLD or serial), the default (POSIX) one on
/// one; negative if HDF5 refuses.
hid_t file_access(int ranks) {
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
#ifdef TRIBOSPH_HAVE_MPI
    if (fapl >= 0 && ranks > 1 && H5Pset_fapl_mpio(fapl, MPI_COMM_WORLD, MPI_INFO_NULL) < 0) {
        H5Pclose(fapl);
        return -1;
    }
#else
    (void)ranks;
#endif
    return fapl;
}

/// A new data transfer property list for `ranks` ranks: collective MPI-IO on several.
hid_t data_transfer(int ranks) {
    const hid_t dxpl = H5Pcreate(H5P_DATASET_XFER);
#ifdef TRIBOSPH_HAVE_MPI
    if (dxpl >= 0 && ranks > 1 && H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE) < 0) {
        H5Pclose(dxpl);
        return -1;
    }
#else
    (void)ranks;
#endif
    return dxpl;
}

/// Switches HDF5's error printing off, and its exit handler: HDF5 1.10's H5Fclose of a file
/// whose flush failed (a full disk) leaves the file's identifier registered with its memory
/// freed, and the handler that closes what is still open at exit (H5_term_library) then
/// dereferences it: a segmentation fault after the run had reported the error. Every file is
/// closed by its Hdf5File, so nothing needs that handler. H5dont_atexit must come first.
void prepare_hdf5() {
    static std::once_flag once;
    std::call_once(once, [] {
        H5dont_atexit();
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    });
}

/// Collects the first "errno = N" of HDF5's error stack (its file drivers report the failed
/// system call so), else the innermost description.
herr_t collect_reason(unsigned n, const H5E_error2_t* e, void* data) {
    auto& reason = *static_cast<std::pair<std::string, int>*>(data);
    const std::string desc = e->desc ? e->desc : "";
    if (n == 0) reason.first = desc;
    const auto at = desc.find("errno = ");
    if (at != std::string::npos && reason.second == 0) reason.second = std::atoi(&desc[at + 8]);
    return 0;
}

/// Why the HDF5 call that just failed did: the system's reason (strerror) if the HDF5 error
/// stack holds one, else HDF5's own words.
std::string failure_reason() {
    std::pair<std::string, int> reason{"", 0};
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_reason, &reason);
    if (reason.second != 0) return std::strerror(reason.second);
    return reason.first.empty() ? "HDF5 error" : "HDF5: " + reason.first;
}

template <class T>
hid_t memory_type() {
    if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
    if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
    if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
    if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
    if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
}

/// Little-endian file types, so files are the same on every machine.
template <class T>
hid_t file_type() {
    if constexpr (std::is_same_v<T, double>) return H5T_IEEE_F64LE;
    if constexpr (std::is_same_v<T, std::int32_t>) return H5T_STD_I32LE;
    if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_STD_U8LE;
    if constexpr (std::is_same_v<T, std::int64_t>) return H5T_STD_I64LE;
    if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_STD_U64LE;
}

}  // namespace

Hdf5File Hdf5File::create(const std::filesystem::path& path, const parallel::Communicator& comm) {
    prepare_hdf5();
    Id file(-1, H5Fclose);  // (closed again if another rank failed)
    write_on_every_rank(comm, [&] {
        const std::string what = "create the HDF5 file";
        if (const int err = injected_write_fault(path, "create"))
            throw OutputError(path, what, std::strerror(err));
        const Id fapl(file_access(comm.size()), H5Pclose);
        if (!fapl.ok()) throw OutputError(path, what, failure_reason());
        file.reset(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()));
        if (!file.ok()) throw OutputError(path, what, failure_reason());
    });
    return Hdf5File(path, file.release(), comm);
}

Hdf5File Hdf5File::open_read_only(const std::filesystem::path& path) {
    prepare_hdf5();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw std::runtime_error(fmt::format("{}: no such file", path.string()));
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0)
        throw std::runtime_error(
            fmt::format("{}: cannot open: not an HDF5 file, or damaged", path.string()));
    return Hdf5File(path, id, parallel::Communicator::serial());
}

Hdf5File::Hdf5File(Hdf5File&& other) noexcept
    : path_(std::move(other.path_)), id_(other.id_), comm_(other.comm_) {
    other.id_ = -1;
}

Hdf5File::~Hdf5File() {
    if (id_ >= 0) H5Fclose(id_);
}

void Hdf5File::close() {
    if (id_ < 0) return;
    collectively([&] {
        const std::string what = "flush and close the HDF5 file";
        if (const int err = injected_write_fault(path_, "close"))
            throw OutputError(path_, what, std::strerror(err));  // the destructor closes it
        const herr_t flushed = H5Fflush(id_, H5F_SCOPE_GLOBAL);
        const std::string reason = flushed < 0 ? failure_reason() : "";
        const herr_t closed = H5Fclose(id_);
        id_ = -1;
        if (flushed < 0) throw OutputError(path_, what, reason);
        if (closed < 0) throw OutputError(path_, what, failure_reason());
    });
}

void Hdf5File::collectively(const std::function<void()>& write) const {
    write_on_every_rank(comm_, write);
}

void Hdf5File::fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("{}: {}", path_.string(), what));
}

void Hdf5File::check_write(const std::string& label, const std::string& what) const {
    if (const int err = injected_write_fault(path_, label))
        throw OutputError(path_, what, std::strerror(err));
}

void Hdf5File::fail_write(const std::string& what) const {
    throw OutputError(path_, what, failure_reason());
}

void Hdf5File::create_group(const std::string& path) {
    collectively([&] {
        const std::string what = fmt::format("create group {}", path);
        check_write(path, what);
        Id g(H5Gcreate2(id_, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        if (!g.ok()) fail_write(what);
    });
}

bool Hdf5File::exists(const std::string& path) const {
    // H5Lexists needs every intermediate link to exist, so check the prefixes one by one.
    for (std::size_t pos = 0; pos != std::string::npos;) {
        pos = path.find('/', pos + 1);
        const std::string prefix = path.substr(0, pos);
        if (!prefix.empty() && prefix != "/" && H5Lexists(id_, prefix.c_str(), H5P_DEFAULT) <= 0)
            return false;
    }
    return true;
}

Hdf5File::OwnedRows::OwnedRows(const parallel::Communicator& comm,
                               const std::vector<std::uint32_t>& gid,
                               const std::vector<std::uint8_t>& owned, std::size_t rows_per_write)
    : gid_(gid),
      owned_(owned),
      ranks_(comm.size()),
      rank_(comm.rank()),
      per_write_(std::max<std::size_t>(1, rows_per_write)) {
    if (gid.size() != owned.size())
        throw std::logic_error("Hdf5File::OwnedRows: as many owned flags as global ids needed");
    const auto mine = static_cast<std::uint64_t>(std::count(owned.begin(), owned.end(), 1));
    total_ = static_cast<std::size_t>(comm.sum(mine));
    const std::size_t window = per_write_ * static_cast<std::size_t>(ranks_);
    windows_ = (total_ + window - 1) / window;
    // Which of this rank's rows each value it will receive is: the global ids, sent as the
    // values will be.
    const auto ranks = static_cast<std::size_t>(ranks_);
    std::vector<double> send;
    std::vector<std::size_t> counts(ranks), received;
    std::size_t i = 0;
    for (std::size_t k = 0; k < windows_; ++k) {
        const std::size_t first = window_first(k), end = std::min(total_, first + window);
        send.clear();
        std::fill(counts.begin(), counts.end(), 0);
        for (; i < gid.size() && gid[i] < end; ++i) {
            if (!owned[i]) continue;
            if (gid[i] < first || (!send.empty() && gid[i] <= send.back()))
                throw std::logic_error("Hdf5File::OwnedRows: global ids not ascending");
            send.push_back(gid[i]);
            ++counts[(gid[i] - first) / per_write_];
        }
        if (ranks_ == 1) continue;
        const std::size_t at = std::min(end, first + static_cast<std::size_t>(rank_) * per_write_);
        const std::vector<double> ids = comm.exchange(send, counts, received);
        if (ids.size() != std::min(end, at + per_write_) - at)
            throw std::logic_error("Hdf5File::OwnedRows: the ranks do not own every row once");
        for (const double g : ids) place_.push_back(static_cast<std::uint32_t>(g - at));
    }
    if (i < gid.size() && std::count(owned.begin() + i, owned.end(), 1) > 0)
        throw std::logic_error("Hdf5File::OwnedRows: a global id beyond the rows");
}

std::size_t Hdf5File::OwnedRows::window_first(std::size_t k) const {
    return k * per_write_ * static_cast<std::size_t>(ranks_);
}

template <class T>
void Hdf5File::write_rows(const std::string& path, const OwnedRows& rows, std::size_t cols,
                          const RowFill<T>& fill) {
    const std::string what = fmt::format("write dataset {}", path);
    const hsize_t dims[2] = {rows.total_, cols};
    Id set(-1, H5Dclose);
    const Id dxpl(data_transfer(comm_.size()), H5Pclose);
    collectively([&] {
        check_write(path, what);
        Id space(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose);
        // Parallel HDF5 allocates every dataset when it is created: no fill values written too.
        Id create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        if (!dxpl.ok() || !space.ok() || !create.ok() ||
            H5Pset_fill_time(create.get(), H5D_FILL_TIME_NEVER) < 0)
            fail_write(what);
        set.reset(H5Dcreate2(id_, path.c_str(), file_type<T>(), space.get(), H5P_DEFAULT,
                             create.get(), H5P_DEFAULT));
        if (!set.ok()) fail_write(what);
    });
    const std::size_t per = rows.per_write_, window = per * static_cast<std::size_t>(rows.ranks_);
    std::vector<T> row(cols), mine(std::max<std::size_t>(1, std::min(per, rows.total_) * cols));
    std::vector<double> send;
    std::vector<std::size_t> counts(static_cast<std::size_t>(rows.ranks_)), received;
    std::size_t i = 0, placed = 0;  // the next local particle, the next place_
    for (std::size_t k = 0; k < rows.windows_; ++k) {
        // This window's values of this rank's owned rows, to the ranks that write them.
        const std::size_t first = rows.window_first(k), end = std::min(rows.total_, first + window);
        send.clear();
        std::fill(counts.begin(), counts.end(), 0);
        for (; i < rows.gid_.size() && rows.gid_[i] < end; ++i) {
            if (!rows.owned_[i]) continue;
            fill(i, row.data());
            send.insert(send.end(), row.begin(), row.end());
            counts[(rows.gid_[i] - first) / per] += cols;
        }
        const std::size_t at = std::min(end, first + static_cast<std::size_t>(rows.rank_) * per);
        const std::size_t count = std::min(end, at + per) - at;
        if (rows.ranks_ == 1) {
            std::copy(send.begin(), send.end(), mine.begin());
        } else {
            const std::vector<double> values = comm_.exchange(send, counts, received);
            for (std::size_t r = 0; r < count; ++r, ++placed)
                for (std::size_t c = 0; c < cols; ++c)
                    mine[rows.place_[placed] * cols + c] = static_cast<T>(values[r * cols + c]);
        }
        collectively([&] {
            Id file(H5Dget_space(set.get()), H5Sclose);
            const hsize_t length[1] = {std::max<std::size_t>(1, count * cols)};
            Id memory(H5Screate_simple(1, length, nullptr), H5Sclose);
            if (!file.ok() || !memory.ok()) fail_write(what);
            const hsize_t start[2] = {at, 0}, extent[2] = {count, cols};
            const herr_t selected =
                count == 0 ? std::min(H5Sselect_none(file.get()), H5Sselect_none(memory.get()))
                           : H5Sselect_hyperslab(file.get(), H5S_SELECT_SET, start, nullptr, extent,
                                                 nullptr);
            if (selected < 0 || H5Dwrite(set.get(), memory_type<T>(), memory.get(), file.get(),
                                         dxpl.get(), mine.data()) < 0)
                fail_write(what);
        });
    }
}

std::vector<std::size_t> Hdf5File::dataset_shape(const std::string& path) const {
    Id set(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.ok()) fail(fmt::format("no dataset {}", path));
    Id space(H5Dget_space(set.get()), H5Sclose);
    const int rank = space.ok() ? H5Sget_simple_extent_ndims(space.get()) : -1;
    if (rank < 0 || rank > 8) fail(fmt::format("cannot read the dimensions of {}", path));
    hsize_t dims[8] = {};
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    return std::vector<std::size_t>(dims, dims + rank);
}

std::uint64_t Hdf5File::dataset_offset(const std::string& path) const {
    Id set(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.ok()) fail(fmt::format("no dataset {}", path));
    const haddr_t offset = H5Dget_offset(set.get());
    if (offset == HADDR_UNDEF) fail(fmt::format("dataset {} has no contiguous storage", path));
    return offset;
}

template <class T>
std::vector<T> Hdf5File::read_dataset(const std::string& path) const {
    std::size_t count = 1;
    for (const std::size_t d : dataset_shape(path)) count *= d;
    std::vector<T> out(count);
    if (count == 0) return out;
    Id set(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.ok() ||
        H5Dread(set.get(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
        fail(fmt::format("cannot read dataset {}", path));
    return out;
}

template <class T>
void Hdf5File::write_attribute(const std::string& object, const std::string& name, const T& value) {
    collectively([&] { write_attribute_here(object, name, value); });
}

template <class T>
void Hdf5File::write_attribute_here(const std::string& object, const std::string& name,
                                    const T& value) {
    const std::string what = fmt::format("write attribute {} of {}", name, object);
    check_write(object + "@" + name, what);
    Id obj(H5Oopen(id_, object.c_str(), H5P_DEFAULT), H5Oclose);
    Id space(H5Screate(H5S_SCALAR), H5Sclose);
    if (!obj.ok() || !space.ok()) fail_write(what);
    if constexpr (std::is_same_v<T, std::string>) {
        Id type(H5Tcopy(H5T_C_S1), H5Tclose);
        if (!type.ok() || H5Tset_size(type.get(), std::max<std::size_t>(value.size(), 1)) < 0 ||
            H5Tset_strpad(type.get(), H5T_STR_NULLPAD) < 0)
            fail_write(what);
        Id attr(
            H5Acreate2(obj.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose);
        const std::string padded = value.empty() ? std::string(1, '\0') : value;
        if (!attr.ok() || H5Awrite(attr.get(), type.get(), padded.data()) < 0)
            fail_write(fmt::format("{} ({} bytes)", what, value.size()));
    } else {
        Id attr(H5Acreate2(obj.get(), name.c_str(), file_type<T>(), space.get(), H5P_DEFAULT,
                           H5P_DEFAULT),
                H5Aclose);
        if (!attr.ok() || H5Awrite(attr.get(), memory_type<T>(), &value) < 0) fail_write(what);
    }
}

bool Hdf5File::has_attribute(const std::string& object, const std::string& name) const {
    const htri_t found = H5Aexists_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT);
    if (found < 0) fail(fmt::format("cannot look for attribute {} on {}", name, object));
    return found > 0;
}

template <class T>
T Hdf5File::read_attribute(const std::string& object, const std::string& name) const {
    Id attr(H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!attr.ok()) fail(fmt::format("no attribute {} on {}", name, object));
    if constexpr (std::is_same_v<T, std::string>) {
        Id stored(H5Aget_type(attr.get()), H5Tclose);
        if (!stored.ok() || H5Tget_class(stored.get()) != H5T_STRING ||
            H5Tis_variable_str(stored.get()) != 0)
            fail(fmt::format("attribute {} of {} is not a fixed-length string", name, object));
        const std::size_t size = H5Tget_size(stored.get());
        if (size == 0 || size > (std::size_t{1} << 30))
            fail(fmt::format("attribute {} of {} has a bad size", name, object));
        Id type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type.get(), size);
        H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
        std::string out(size, '\0');
        if (H5Aread(attr.get(), type.get(), out.data()) < 0)
            fail(fmt::format("cannot read attribute {} of {}", name, object));
        out.resize(out.find('\0') == std::string::npos ? size : out.find('\0'));
        return out;
    } else {
        T value{};
        if (H5Aread(attr.get(), memory_type<T>(), &value) < 0)
            fail(fmt::format("cannot read attribute {} of {}", name, object));
        return value;
    }
}

Hdf5File::RowSelection::RowSelection(std::size_t length, const std::vector<std::uint32_t>& rows)
    : count_(rows.size()), length_(length) {
    prepare_hdf5();
    const hsize_t dims[1] = {length};
    space_ = H5Screate_simple(1, dims, nullptr);
    if (space_ < 0) throw std::runtime_error("cannot create a dataspace for a row selection");
    const std::vector<hsize_t> coords(rows.begin(), rows.end());
    const herr_t selected =
        coords.empty() ? H5Sselect_none(space_)
                       : H5Sselect_elements(space_, H5S_SELECT_SET, coords.size(), coords.data());
    if (selected < 0) {
        H5Sclose(space_);
        throw std::runtime_error(fmt::format("cannot select {} rows of {}", rows.size(), length));
    }
}

Hdf5File::RowSelection::~RowSelection() {
    if (space_ >= 0) H5Sclose(space_);
}

template <class T>
std::vector<T> Hdf5File::read_dataset_rows(const std::string& path,
                                           const RowSelection& rows) const {
    const std::vector<std::size_t> shape = dataset_shape(path);
    if (shape.size() != 1 || shape[0] != rows.length())
        fail(fmt::format("dataset {} does not hold {} rows", path, rows.length()));
    std::vector<T> out(rows.size());
    if (out.empty()) return out;
    Id set(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose);
    const hsize_t count[1] = {rows.size()};
    Id memory(H5Screate_simple(1, count, nullptr), H5Sclose);
    if (!set.ok() || !memory.ok() ||
        H5Dread(set.get(), memory_type<T>(), memory.get(), rows.space_, H5P_DEFAULT, out.data()) <
            0)
        fail(fmt::format("cannot read {} rows of dataset {}", rows.size(), path));
    return out;
}

template <class T>
void Hdf5File::read_dataset_slab(const std::string& path, std::size_t first, std::size_t count,
                                 T* out) const {
    if (count == 0) return;
    Id set(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.ok()) fail(fmt::format("no dataset {}", path));
    Id space(H5Dget_space(set.get()), H5Sclose);
    const hsize_t start[1] = {first}, n[1] = {count};
    Id memory(H5Screate_simple(1, n, nullptr), H5Sclose);
    if (!space.ok() || !memory.ok() ||
        H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, n, nullptr) < 0 ||
        H5Dread(set.get(), memory_type<T>(), memory.get(), space.get(), H5P_DEFAULT, out) < 0)
        fail(fmt::format("cannot read rows {} to {} of dataset {}", first, first + count, path));
}

template std::vector<double> Hdf5File::read_dataset_rows<double>(const std::string&,
                                                                 const RowSelection&) const;
template std::vector<std::int32_t> Hdf5File::read_dataset_rows<std::int32_t>(
    const std::string&, const RowSelection&) const;
template std::vector<std::uint8_t> Hdf5File::read_dataset_rows<std::uint8_t>(
    const std::string&, const RowSelection&) const;
template void Hdf5File::read_dataset_slab<double>(const std::string&, std::size_t, std::size_t,
                                                  double*) const;
template void Hdf5File::read_dataset_slab<std::int32_t>(const std::string&, std::size_t,
                                                        std::size_t, std::int32_t*) const;
template void Hdf5File::read_dataset_slab<std::uint8_t>(const std::string&, std::size_t,
                                                        std::size_t, std::uint8_t*) const;

template void Hdf5File::write_rows<double>(const std::string&, const OwnedRows&, std::size_t,
                                           const RowFill<double>&);
template void Hdf5File::write_rows<std::int32_t>(const std::string&, const OwnedRows&, std::size_t,
                                                 const RowFill<std::int32_t>&);
template void Hdf5File::write_rows<std::uint8_t>(const std::string&, const OwnedRows&, std::size_t,
                                                 const RowFill<std::uint8_t>&);
template std::vector<double> Hdf5File::read_dataset<double>(const std::string&) const;
template std::vector<std::int32_t> Hdf5File::read_dataset<std::int32_t>(const std::string&) const;
template std::vector<std::uint8_t> Hdf5File::read_dataset<std::uint8_t>(const std::string&) const;
template void Hdf5File::write_attribute<double>(const std::string&, const std::string&,
                                                const double&);
template void Hdf5File::write_attribute<std::int64_t>(const std::string&, const std::string&,
                                                      const std::int64_t&);
template void Hdf5File::write_attribute<std::uint64_t>(const std::string&, const std::string&,
                                                       const std::uint64_t&);
template void Hdf5File::write_attribute<std::string>(const std::string&, const std::string&,
                                                     const std::string&);
template double Hdf5File::read_attribute<double>(const std::string&, const std::string&) const;
template std::int64_t Hdf5File::read_attribute<std::int64_t>(const std::string&,
                                                             const std::string&) const;
template std::uint64_t Hdf5File::read_attribute<std::uint64_t>(const std::string&,
                                                               const std::string&) const;
template std::string Hdf5File::read_attribute<std::string>(const std::string&,
                                                           const std::string&) const;

}  // namespace tribosph::io
