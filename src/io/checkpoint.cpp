#include "io/checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "io/file_output.hpp"
#include "io/fnv1a_hash.hpp"
#include "io/hdf5_file.hpp"
#include "io/input_error.hpp"
#include "io/row_checksum.hpp"
#include "io/source_commit.hpp"

namespace tribosph::io {
namespace {

constexpr const char* kFormat = "tribosph checkpoint";
/// 2: the ledger holds the energies at t = 0; 3: the checksum of each dataset a RowChecksum
/// (independent of the rank count; was FNV-1a of the whole array); 4: the ledger holds the energy
/// guard's reference (largest budget term so far, residual at the first check); 5: the staggered
/// step's start bracket (rates/du_start, formed in the step before) and whether it is known
/// (start_bracket_known). Version 4 is read too (kOldestReadable): the run continues as after a
/// rewind, the first step forming its start bracket itself; older versions are refused by name
/// (read_fields): they lack what a continuation of the same physics needs.
constexpr std::int64_t kFormatVersion = 5;
constexpr std::int64_t kOldestReadable = 4;
/// The first version that holds the staggered step's start bracket.
constexpr std::int64_t kStartBracketVersion = 5;

using State = particles::ParticleState;
using Rates = particles::Rates;
using Field = particles::Field State::*;
using RateField = particles::Field Rates::*;

constexpr std::pair<const char*, Field> kStateFields[] = {
    {"x", &State::x},     {"y", &State::y},     {"z", &State::z},     {"vx", &State::vx},
    {"vy", &State::vy},   {"vz", &State::vz},   {"rho", &State::rho}, {"u", &State::u},
    {"sxx", &State::sxx}, {"syy", &State::syy}, {"szz", &State::szz}, {"sxy", &State::sxy},
    {"sxz", &State::sxz}, {"syz", &State::syz}};

constexpr std::pair<const char*, RateField> kRateFields[] = {
    {"drho", &Rates::drho},       {"du", &Rates::du},
    {"du_visc", &Rates::du_visc}, {"ax", &Rates::ax},
    {"ay", &Rates::ay},           {"az", &Rates::az},
    {"dsxx", &Rates::dsxx},       {"dsyy", &Rates::dsyy},
    {"dszz", &Rates::dszz},       {"dsxy", &Rates::dsxy},
    {"dsxz", &Rates::dsxz},       {"dsyz", &Rates::dsyz},
    {"fx_int", &Rates::fx_int},   {"fy_int", &Rates::fy_int},
    {"fz_int", &Rates::fz_int},   {"du_start", &Rates::du_start}};

using Observed = double analysis::Observables::*;
constexpr std::pair<const char*, Observed> kObservedFields[] = {
    {"F_fri", &analysis::Observables::F_fri},
    {"F_fri_spring", &analysis::Observables::F_fri_spring},
    {"F_fri_interface", &analysis::Observables::F_fri_interface},
    {"F_nor", &analysis::Observables::F_nor},
    {"F_nor_spring", &analysis::Observables::F_nor_spring},
    {"F_nor_interface", &analysis::Observables::F_nor_interface},
    {"cof", &analysis::Observables::cof},
    {"bottom_vx", &analysis::Observables::bottom_vx},
    {"kinetic", &analysis::Observables::kinetic},
    {"internal", &analysis::Observables::internal},
    {"spring", &analysis::Observables::spring},
    {"power_drive", &analysis::Observables::power_drive},
    {"power_dissipation", &analysis::Observables::power_dissipation},
    {"power_load", &analysis::Observables::power_load},
    {"power_interface", &analysis::Observables::power_interface},
    {"power_viscosity", &analysis::Observables::power_viscosity}};

/// Calls f.scalar / f.text / f.array for every field of a checkpoint of format `version`, in one
/// fixed order that the writer and the reader (and so the checksum) share. `C` is Checkpoint
/// (read) or const CheckpointView (written).
template <class C, class F>
void visit_fields(C& c, F& f, std::int64_t version = kFormatVersion) {
    const bool start_bracket = version >= kStartBracketVersion;
    auto& s = c.simulation;
    f.text("/", "config_toml", c.config_toml);
    f.scalar("/", "step", s.steps_done);
    f.scalar("/", "dt_s", s.dt);
    f.scalar("/", "time_s", s.state.time);
    f.scalar("/", "contacts", s.contacts);
    f.scalar("/", "neighbour_builds", s.neighbour_builds);
    f.scalar("/", "list_kappa_h_max_m", s.list_kappa_h_max);
    if (start_bracket) f.scalar("/", "start_bracket_known", s.start_bracket_known);
    for (const auto& [name, field] : kStateFields)
        f.array(std::string("/state/") + name, s.state.*field);
    for (const auto& [name, field] : kRateFields)
        if (start_bracket || field != &Rates::du_start)
            f.array(std::string("/rates/") + name, s.rates.*field);

    auto& t = c.tags;
    f.array("/tags/mass", t.mass);
    f.array("/tags/x0", t.x0);
    f.array("/tags/y0", t.y0);
    f.array("/tags/z0", t.z0);
    f.array("/tags/body", t.body);
    f.array("/tags/layer", t.layer);
    f.array("/tags/fixed", t.fixed);

    f.array("/neighbors/x_build", s.list_x);
    f.array("/neighbors/y_build", s.list_y);
    f.array("/neighbors/z_build", s.list_z);

    auto& l = c.ledger;
    f.scalar("/ledger", "work_drive_J", l.work_drive);
    f.scalar("/ledger", "work_dissipation_J", l.work_dissipation);
    f.scalar("/ledger", "work_load_J", l.work_load);
    f.scalar("/ledger", "work_interface_J", l.work_interface);
    f.scalar("/ledger", "heat_viscosity_J", l.heat_viscosity);
    f.scalar("/ledger", "kinetic_start_J", l.kinetic_start);
    f.scalar("/ledger", "internal_start_J", l.internal_start);
    f.scalar("/ledger", "spring_start_J", l.spring_start);
    f.scalar("/ledger", "scale_max_J", l.scale_max);
    f.scalar("/ledger", "reference_residual_J", l.reference_residual);
    f.scalar("/ledger", "has_reference", l.has_reference);
    for (const auto& [name, field] : kObservedFields)
        f.scalar("/ledger", (std::string("previous_") + name).c_str(), l.previous.*field);
}

/// How a scalar of type T is stored: long as int64, size_t as uint64, double as double.
template <class T>
using Stored =
    std::conditional_t<std::is_floating_point_v<T>, double,
                       std::conditional_t<std::is_signed_v<T>, std::int64_t, std::uint64_t>>;

/// How a per-particle array of T is stored (the body enum as its uint8 value).
template <class T, bool = std::is_enum_v<T>>
struct StoredElementOf {
    using type = T;
};
template <class T>
struct StoredElementOf<T, true> {
    using type = std::underlying_type_t<T>;
};
template <class T>
using StoredElement = typename StoredElementOf<T>::type;

void hash_named(Fnv1aHash& hash, const std::string& name, const void* data, std::size_t bytes) {
    hash.add(name);
    hash.add(data, bytes);
}

/// Writes every field, each rank its own rows, and hashes them (collective).
class Writer {
  public:
    Writer(Hdf5File& file, const Hdf5File::OwnedRows& rows, const particles::ParticleTags& tags,
           const parallel::Communicator& comm, Fnv1aHash& hash)
        : file_(file), rows_(rows), tags_(tags), comm_(comm), hash_(hash) {}

    template <class T>
    void scalar(const char* object, const char* name, const T& value) {
        const Stored<T> v = static_cast<Stored<T>>(value);
        file_.write_attribute(object, name, v);
        hash_named(hash_, std::string(object) + "@" + name, &v, sizeof v);
    }
    void text(const char* object, const char* name, const std::string& value) {
        file_.write_attribute(object, name, value);
        hash_named(hash_, std::string(object) + "@" + name, value.data(), value.size());
    }
    template <class T, class A>
    void array(const std::string& path, const std::vector<T, A>& values) {
        using S = StoredElement<T>;
        file_.write_rows<S>(path, rows_, 1,
                            [&](std::size_t i, S* row) { *row = static_cast<S>(values[i]); });
        RowChecksum sum;
        for (std::size_t i = 0; i < values.size(); ++i)
            if (tags_.owned[i]) sum.add(tags_.gid[i], static_cast<S>(values[i]));
        const std::uint64_t whole = comm_.sum(sum.value());
        hash_named(hash_, path, &whole, sizeof whole);
    }

  private:
    Hdf5File& file_;
    const Hdf5File::OwnedRows& rows_;
    const particles::ParticleTags& tags_;
    const parallel::Communicator& comm_;
    Fnv1aHash& hash_;
};

/// Reads every field (visit_fields) in one of two ways: through `hash` (verify), every dataset
/// whole, `chunk_rows` values at a time, keeping the scalars and the text but none of the arrays;
/// or without hashing, keeping the `rows` of every dataset (every row when null).
class Reader {
  public:
    Reader(const Hdf5File& file, std::size_t n, Fnv1aHash* hash, std::size_t chunk_rows,
           const Hdf5File::RowSelection* rows)
        : file_(file), n_(n), hash_(hash), chunk_rows_(chunk_rows), rows_(rows) {}

    template <class T>
    void scalar(const char* object, const char* name, T& value) {
        const Stored<T> v = file_.read_attribute<Stored<T>>(object, name);
        if (hash_) hash_named(*hash_, std::string(object) + "@" + name, &v, sizeof v);
        value = static_cast<T>(v);
    }
    void text(const char* object, const char* name, std::string& value) {
        value = file_.read_attribute<std::string>(object, name);
        if (hash_) hash_named(*hash_, std::string(object) + "@" + name, value.data(), value.size());
    }
    template <class T, class A>
    void array(const std::string& path, std::vector<T, A>& values) {
        using S = StoredElement<T>;
        const auto shape = file_.dataset_shape(path);
        if (shape.size() != 1 || shape[0] != n_)
            throw std::runtime_error(
                fmt::format("{}: dataset {} does not hold {} values (n_particles)",
                            file_.path().string(), path, n_));
        if (hash_) {  // the writer's RowChecksum, chunk by chunk
            RowChecksum sum;
            std::vector<S> chunk(std::max<std::size_t>(1, std::min(chunk_rows_, n_)));
            for (std::size_t first = 0; first < n_; first += chunk.size()) {
                const std::size_t count = std::min(chunk.size(), n_ - first);
                file_.read_dataset_slab(path, first, count, chunk.data());
                for (std::size_t k = 0; k < count; ++k) sum.add(first + k, chunk[k]);
            }
            const std::uint64_t whole = sum.value();
            hash_named(*hash_, path, &whole, sizeof whole);
            return;
        }
        const auto stored =
            rows_ ? file_.read_dataset_rows<S>(path, *rows_) : file_.read_dataset<S>(path);
        values.resize(stored.size());
        for (std::size_t i = 0; i < stored.size(); ++i) values[i] = static_cast<T>(stored[i]);
    }

  private:
    const Hdf5File& file_;
    std::size_t n_;
    Fnv1aHash* hash_;
    std::size_t chunk_rows_;
    const Hdf5File::RowSelection* rows_;
};

/// The commit of the binary that wrote a checkpoint ("unknown" before checkpoints said it).
std::string written_by(const Hdf5File& h5) {
    return h5.has_attribute("/", "tribosph_commit")
               ? h5.read_attribute<std::string>("/", "tribosph_commit")
               : std::string("unknown");
}

/// Opens a checkpoint and checks its format and version; `f(h5, n_particles, version)` reads the
/// rest. Every failure becomes an io::InputError naming the file.
template <class F>
void read_fields(const std::filesystem::path& file, F&& f) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw InputError(
            fmt::format("{}: cannot read the checkpoint: no such file", file.string()));
    try {
        const Hdf5File h5 = Hdf5File::open_read_only(file);
        if (h5.read_attribute<std::string>("/", "format") != kFormat)
            throw std::runtime_error(fmt::format("{}: not a tribosph checkpoint", file.string()));
        const auto version = h5.read_attribute<std::int64_t>("/", "format_version");
        if (version < kOldestReadable || version > kFormatVersion)  // not damage: said as it is
            throw InputError(fmt::format(
                "{}: checkpoint format version {}, this tribosph reads versions {} to {}: "
                "continue it with the tribosph that wrote it (its attribute tribosph_version), "
                "or start the run anew",
                file.string(), version, kOldestReadable, kFormatVersion));
        const auto n =
            static_cast<std::size_t>(h5.read_attribute<std::uint64_t>("/", "n_particles"));
        f(h5, n, version);
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(
            fmt::format("{} (the checkpoint is damaged or not a tribosph checkpoint)", e.what()));
    }
}

/// A checkpoint older than the start bracket: its run continues as after a rewind, the next step
/// forming the bracket in its state pass (the bracket's array sized as the rates read).
void without_start_bracket_before(std::int64_t version, Checkpoint& c) {
    if (version >= kStartBracketVersion) return;
    auto& s = c.simulation;
    s.start_bracket_known = false;
    s.rates.du_start.assign(s.rates.du.size(), 0.0);
}

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const CheckpointView& checkpoint,
                      const parallel::Communicator& comm) {
    const Hdf5File::OwnedRows rows(comm, checkpoint.tags.gid, checkpoint.tags.owned);
    replace_file_atomically(
        file,
        [&](const std::filesystem::path& tmp) {
            Hdf5File h5 = Hdf5File::create(tmp, comm);
            h5.write_attribute<std::string>("/", "format", kFormat);
            h5.write_attribute("/", "format_version", kFormatVersion);
            h5.write_attribute<std::string>("/", "tribosph_version", TRIBOSPH_VERSION);
            h5.write_attribute<std::string>("/", "tribosph_commit", source_commit());
            for (const char* group : {"/state", "/rates", "/tags", "/neighbors", "/ledger"})
                h5.create_group(group);
            Fnv1aHash hash;
            Writer writer(h5, rows, checkpoint.tags, comm, hash);
            writer.scalar("/", "n_particles", rows.total());
            visit_fields(checkpoint, writer);
            h5.write_attribute("/", "checksum", hash.value());
            h5.close();
        },
        comm);
}

void verify_checkpoint(const std::filesystem::path& file, std::size_t chunk_rows) {
    read_fields(file, [&](const Hdf5File& h5, std::size_t n, std::int64_t version) {
        Fnv1aHash hash;
        Checkpoint fields;  // its arrays stay empty
        std::size_t stored_n = 0;
        Reader reader(h5, n, &hash, chunk_rows, nullptr);
        reader.scalar("/", "n_particles", stored_n);
        visit_fields(fields, reader, version);
        const auto stored = h5.read_attribute<std::uint64_t>("/", "checksum");
        if (stored != hash.value())
            throw InputError(
                fmt::format("{}: checksum mismatch (stored {:#018x}, computed {:#018x}): "
                            "the checkpoint is damaged",
                            file.string(), stored, hash.value()));
    });
}

Checkpoint read_checkpoint_rows(const std::filesystem::path& file,
                                const std::vector<std::uint32_t>& rows) {
    Checkpoint c;
    read_fields(file, [&](const Hdf5File& h5, std::size_t n, std::int64_t version) {
        c.n_particles = n;
        c.tribosph_commit = written_by(h5);
        for (std::size_t k = 0; k < rows.size(); ++k)
            if (rows[k] >= n || (k > 0 && rows[k] <= rows[k - 1]))
                throw std::runtime_error(
                    fmt::format("{}: row {} is not in ascending order below n_particles = {}",
                                file.string(), rows[k], n));
        const Hdf5File::RowSelection selection(n, rows);
        Reader reader(h5, n, nullptr, 0, &selection);
        visit_fields(c, reader, version);
        without_start_bracket_before(version, c);
    });
    return c;
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
    verify_checkpoint(file);
    Checkpoint c;
    read_fields(file, [&](const Hdf5File& h5, std::size_t n, std::int64_t version) {
        c.n_particles = n;
        c.tribosph_commit = written_by(h5);
        Reader reader(h5, n, nullptr, 0, nullptr);
        visit_fields(c, reader, version);
        without_start_bracket_before(version, c);
    });
    return c;
}

}  // namespace tribosph::io
