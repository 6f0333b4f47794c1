#include "io/snapshot_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <regex>

#include "integrate/simulation.hpp"
#include "io/file_output.hpp"
#include "io/hdf5_file.hpp"
#include "io/input_error.hpp"
#include "sph/equation_of_state.hpp"

namespace tribosph::io {
namespace {

namespace fs = std::filesystem;

const char* const kXdmfName = "snapshots.xdmf";
const std::regex kSnapshotName(R"(snapshot_(\d+)\.h5)");

/// Writes the snapshot of `sim`'s current state to `file`, every rank its own particles' rows
/// (collective), each dataset straight from the simulation's arrays.
void write_snapshot_file(const fs::path& file, const integrate::Simulation& sim) {
    const auto& s = sim.state();
    const auto& t = sim.tags();
    const auto& r = sim.rates();
    const sph::SphModel& sph = sim.sph_model();
    const Hdf5File::OwnedRows rows(sim.comm(), t.gid, t.owned);
    Hdf5File h5 = Hdf5File::create(file, sim.comm());
    h5.write_attribute<std::string>("/", "format", "tribosph snapshot");
    h5.write_attribute("/", "step", static_cast<std::int64_t>(sim.steps_done()));
    h5.write_attribute("/", "time_s", s.time);
    h5.write_attribute("/", "n_particles", static_cast<std::uint64_t>(rows.total()));
    for (const particles::Body b : {particles::Body::substrate, particles::Body::slider}) {
        const model::BodyModel& body = sim.cg().body(b);
        const model::Material& m = body.material;
        h5.write_attribute<std::string>(
            "/", fmt::format("material_{}", static_cast<int>(b)),
            fmt::format("{} a = {} angstrom, N_l = {}, rho0 = {} kg/m3, mu = {} GPa, K = {} GPa",
                        model::lattice_name(m.lattice), m.a_angstrom, body.n_l, body.rho0,
                        m.shear_modulus_GPa, m.bulk_modulus_GPa));
    }
    const auto vector = [&](const char* name, const particles::Field& x, const particles::Field& y,
                            const particles::Field& z) {
        h5.write_rows<double>(name, rows, 3, [&](std::size_t i, double* row) {
            row[0] = x[i], row[1] = y[i], row[2] = z[i];
        });
    };
    const auto scalar = [&](const char* name, const Hdf5File::RowFill<double>& value) {
        h5.write_rows<double>(name, rows, 1, value);
    };
    const auto field = [&](const char* name, const particles::Field& v) {
        scalar(name, [&](std::size_t i, double* row) { *row = v[i]; });
    };
    const auto integer = [&](const char* name, const auto& v) {
        h5.write_rows<std::int32_t>(name, rows, 1, [&](std::size_t i, std::int32_t* row) {
            *row = static_cast<std::int32_t>(v[i]);
        });
    };
    const particles::PeriodicBox& box = sph.periodic;
    h5.write_rows<double>(kSnapshotPositions, rows, 3, [&](std::size_t i, double* row) {
        row[0] = box.in_box(0, s.x[i]), row[1] = box.in_box(1, s.y[i]), row[2] = s.z[i];
    });
    if (box.any()) {
        h5.write_rows<std::int32_t>(kSnapshotImages, rows, 3,
                                    [&](std::size_t i, std::int32_t* row) {
                                        row[0] = static_cast<std::int32_t>(box.image(0, s.x[i]));
                                        row[1] = static_cast<std::int32_t>(box.image(1, s.y[i]));
                                        row[2] = 0;
                                    });
        vector(kSnapshotUnwrapped, s.x, s.y, s.z);
    }
    vector("velocity_m_s", s.vx, s.vy, s.vz);
    integer("body", t.body);
    integer("material", t.body);  // one material a body
    integer("layer", t.layer);
    integer("fixed", t.fixed);
    field("density_kg_m3", s.rho);
    scalar("pressure_Pa", [&](std::size_t i, double* row) {
        *row = sph::equation_of_state(sph, t.body[i], s.rho[i], s.u[i]).p;
    });
    field("internal_energy_J_kg", s.u);
    field("S_xx_Pa", s.sxx);
    field("S_yy_Pa", s.syy);
    field("S_zz_Pa", s.szz);
    field("S_xy_Pa", s.sxy);
    field("S_xz_Pa", s.sxz);
    field("S_yz_Pa", s.syz);
    scalar("von_mises_Pa", [&](std::size_t i, double* row) {
        const double normal = s.sxx[i] * s.sxx[i] + s.syy[i] * s.syy[i] + s.szz[i] * s.szz[i];
        const double shear = s.sxy[i] * s.sxy[i] + s.sxz[i] * s.sxz[i] + s.syz[i] * s.syz[i];
        *row = std::sqrt(1.5 * (normal + 2.0 * shear));
    });
    vector("interface_force_N", r.fx_int, r.fy_int, r.fz_int);
    h5.write_rows<std::int32_t>("contact", rows, 1, [&](std::size_t i, std::int32_t* row) {
        *row = r.fx_int[i] != 0.0 || r.fy_int[i] != 0.0 || r.fz_int[i] != 0.0;
    });
    h5.close();
}

}  // namespace

SnapshotWriter::SnapshotWriter(fs::path dir, std::vector<SnapshotEntry> existing)
    : dir_(std::move(dir)), entries_(std::move(existing)) {}

std::string SnapshotWriter::file_name(long step) {
    return fmt::format("snapshot_{:06}.h5", step);
}

void SnapshotWriter::write(const integrate::Simulation& sim) {
    const auto& comm = sim.comm();
    const long step = sim.steps_done();
    write_on_every_rank(comm, [&] {
        if (comm.is_root()) io::create_directories(dir_);
    });
    const std::string name = file_name(step);
    replace_file_atomically(
        dir_ / name, [&](const fs::path& tmp) { write_snapshot_file(tmp, sim); }, comm);
    std::erase_if(entries_, [&](const SnapshotEntry& e) { return e.step == step; });
    entries_.push_back({step, sim.state().time, static_cast<std::size_t>(sim.cg().n_cg), name,
                        sim.sph_model().periodic.any()});
    if (comm.is_root()) write_index();
}

void SnapshotWriter::write_index() const {
    write_file_atomically(dir_ / kXdmfName, xdmf_series(entries_));
}

std::vector<SnapshotEntry> SnapshotWriter::scan(const fs::path& dir, long last_step,
                                                std::vector<fs::path>& later) {
    std::vector<SnapshotEntry> entries;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return entries;
    for (const auto& item : fs::directory_iterator(dir)) {
        const std::string name = item.path().filename().string();
        std::smatch m;
        if (!std::regex_match(name, m, kSnapshotName)) continue;
        const long step = std::stol(m[1].str());
        if (step > last_step) {
            later.push_back(item.path());
            continue;
        }
        try {
            const Hdf5File h5 = Hdf5File::open_read_only(item.path());
            entries.push_back({step, h5.read_attribute<double>("/", "time_s"),
                               h5.read_attribute<std::uint64_t>("/", "n_particles"), name,
                               h5.exists(kSnapshotImages)});
        } catch (const std::exception& e) {
            throw InputError(
                fmt::format("{} (a snapshot of the run to restart; remove it to go on)", e.what()));
        }
    }
    std::sort(entries.begin(), entries.end(),
              [](const SnapshotEntry& a, const SnapshotEntry& b) { return a.step < b.step; });
    return entries;
}

void SnapshotWriter::remove_series(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return;
    std::vector<fs::path> doomed;
    for (const auto& item : fs::directory_iterator(dir)) {
        const std::string name = item.path().filename().string();
        if (name == kXdmfName || std::regex_match(name, kSnapshotName))
            doomed.push_back(item.path());
    }
    for (const auto& p : doomed) fs::remove(p);
}

}  // namespace tribosph::io
