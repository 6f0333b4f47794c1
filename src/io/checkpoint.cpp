#include "io/checkpoint.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "io/file_output.hpp"
#include "io/fnv1a_hash.hpp"
#include "io/hdf5_file.hpp"
#include "io/input_error.hpp"

namespace tribosph::io {
namespace {

constexpr const char* kFormat = "tribosph checkpoint";
constexpr std::int64_t kFormatVersion = 2;  // 2: the ledger holds the energies at t = 0

using State = particles::ParticleState;
using Rates = particles::Rates;
using Field = std::vector<double> State::*;
using RateField = std::vector<double> Rates::*;

constexpr std::pair<const char*, Field> kStateFields[] = {
    {"x", &State::x},     {"y", &State::y},     {"z", &State::z},     {"vx", &State::vx},
    {"vy", &State::vy},   {"vz", &State::vz},   {"rho", &State::rho}, {"u", &State::u},
    {"sxx", &State::sxx}, {"syy", &State::syy}, {"szz", &State::szz}, {"sxy", &State::sxy},
    {"sxz", &State::sxz}, {"syz", &State::syz}};

constexpr std::pair<const char*, RateField> kRateFields[] = {
    {"drho", &Rates::drho},     {"du", &Rates::du},         {"du_visc", &Rates::du_visc},
    {"ax", &Rates::ax},         {"ay", &Rates::ay},         {"az", &Rates::az},
    {"dsxx", &Rates::dsxx},     {"dsyy", &Rates::dsyy},     {"dszz", &Rates::dszz},
    {"dsxy", &Rates::dsxy},     {"dsxz", &Rates::dsxz},     {"dsyz", &Rates::dsyz},
    {"fx_int", &Rates::fx_int}, {"fy_int", &Rates::fy_int}, {"fz_int", &Rates::fz_int}};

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

/// Calls f.scalar / f.text / f.array for every field of a checkpoint, in one fixed order that
/// the writer and the reader (and so the checksum) share. `C` is Checkpoint (read) or const
/// CheckpointView (written).
template <class C, class F>
void visit_fields(C& c, F& f) {
    auto& s = c.simulation;
    f.text("/", "config_toml", c.config_toml);
    f.scalar("/", "step", s.steps_done);
    f.scalar("/", "dt_s", s.dt);
    f.scalar("/", "time_s", s.state.time);
    f.scalar("/", "contacts", s.contacts);
    f.scalar("/", "neighbour_builds", s.neighbour_builds);
    f.scalar("/", "list_kappa_h_max_m", s.list_kappa_h_max);
    for (const auto& [name, field] : kStateFields)
        f.array(std::string("/state/") + name, s.state.*field);
    for (const auto& [name, field] : kRateFields)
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

class Writer {
  public:
    Writer(Hdf5File& file, Fnv1aHash& hash) : file_(file), hash_(hash) {}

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
    template <class T>
    void array(const std::string& path, const std::vector<T>& values) {
        const auto* data = reinterpret_cast<const StoredElement<T>*>(values.data());
        file_.write_dataset(path, data, values.size());
        hash_named(hash_, path, values.data(), values.size() * sizeof(T));
    }

  private:
    Hdf5File& file_;
    Fnv1aHash& hash_;
};

class Reader {
  public:
    Reader(const Hdf5File& file, Fnv1aHash& hash, std::size_t n)
        : file_(file), hash_(hash), n_(n) {}

    template <class T>
    void scalar(const char* object, const char* name, T& value) {
        const Stored<T> v = file_.read_attribute<Stored<T>>(object, name);
        hash_named(hash_, std::string(object) + "@" + name, &v, sizeof v);
        value = static_cast<T>(v);
    }
    void text(const char* object, const char* name, std::string& value) {
        value = file_.read_attribute<std::string>(object, name);
        hash_named(hash_, std::string(object) + "@" + name, value.data(), value.size());
    }
    template <class T>
    void array(const std::string& path, std::vector<T>& values) {
        const auto shape = file_.dataset_shape(path);
        if (shape.size() != 1 || shape[0] != n_)
            throw std::runtime_error(
                fmt::format("{}: dataset {} does not hold {} values (n_particles)",
                            file_.path().string(), path, n_));
        const auto stored = file_.read_dataset<StoredElement<T>>(path);
        values.resize(stored.size());
        for (std::size_t i = 0; i < stored.size(); ++i) values[i] = static_cast<T>(stored[i]);
        hash_named(hash_, path, values.data(), values.size() * sizeof(T));
    }

  private:
    const Hdf5File& file_;
    Fnv1aHash& hash_;
    std::size_t n_;
};

}  // namespace

void write_checkpoint(const std::filesystem::path& file, const CheckpointView& checkpoint) {
    replace_file_atomically(file, [&](const std::filesystem::path& tmp) {
        Hdf5File h5 = Hdf5File::create(tmp);
        h5.write_attribute<std::string>("/", "format", kFormat);
        h5.write_attribute("/", "format_version", kFormatVersion);
        h5.write_attribute<std::string>("/", "tribosph_version", TRIBOSPH_VERSION);
        for (const char* group : {"/state", "/rates", "/tags", "/neighbors", "/ledger"})
            h5.create_group(group);
        Fnv1aHash hash;
        Writer writer(h5, hash);
        writer.scalar("/", "n_particles", checkpoint.simulation.state.size());
        visit_fields(checkpoint, writer);
        h5.write_attribute("/", "checksum_fnv1a64", hash.value());
        h5.close();
    });
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw InputError(
            fmt::format("{}: cannot read the checkpoint: no such file", file.string()));
    Checkpoint c;
    std::uint64_t stored = 0, computed = 0;
    try {
        const Hdf5File h5 = Hdf5File::open_read_only(file);
        if (h5.read_attribute<std::string>("/", "format") != kFormat)
            throw std::runtime_error(fmt::format("{}: not a tribosph checkpoint", file.string()));
        const auto version = h5.read_attribute<std::int64_t>("/", "format_version");
        if (version != kFormatVersion)
            throw std::runtime_error(
                fmt::format("{}: checkpoint format version {}, this tribosph "
                            "reads version {}",
                            file.string(), version, kFormatVersion));
        Fnv1aHash hash;
        std::size_t n = 0;
        Reader(h5, hash, 0).scalar("/", "n_particles", n);
        Reader reader(h5, hash, n);
        visit_fields(c, reader);
        stored = h5.read_attribute<std::uint64_t>("/", "checksum_fnv1a64");
        computed = hash.value();
    } catch (const std::exception& e) {
        throw InputError(
            fmt::format("{} (the checkpoint is damaged or not a tribosph checkpoint)", e.what()));
    }
    if (stored != computed)
        throw InputError(
            fmt::format("{}: checksum mismatch (stored {:#018x}, computed {:#018x}): "
                        "the checkpoint is damaged",
                        file.string(), stored, computed));
    return c;
}

}  // namespace tribosph::io
