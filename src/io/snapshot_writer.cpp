#include "io/snapshot_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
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

std::vector<double> interleave(const std::vector<double>& x, const std::vector<double>& y,
                               const std::vector<double>& z) {
    std::vector<double> out(3 * x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        out[3 * i] = x[i];
        out[3 * i + 1] = y[i];
        out[3 * i + 2] = z[i];
    }
    return out;
}

template <class T>
std::vector<std::int32_t> as_int32(const std::vector<T>& v) {
    std::vector<std::int32_t> out(v.size());
    std::transform(v.begin(), v.end(), out.begin(),
                   [](T x) { return static_cast<std::int32_t>(x); });
    return out;
}

/// The whole model at one step, gathered from the ranks.
struct Whole {
    long step;
    particles::ParticleState state;
    particles::ParticleTags tags;
    particles::Rates rates;
};

void write_snapshot_file(const fs::path& file, const Whole& whole, const sph::SphModel& sph) {
    const auto& s = whole.state;
    const auto& t = whole.tags;
    const auto& r = whole.rates;
    const std::size_t n = s.size();
    std::vector<double> pressure(n), von_mises(n);
    for (std::size_t i = 0; i < n; ++i) {
        pressure[i] = sph::equation_of_state(sph, s.rho[i], s.u[i]).p;
        const double normal = s.sxx[i] * s.sxx[i] + s.syy[i] * s.syy[i] + s.szz[i] * s.szz[i];
        const double shear = s.sxy[i] * s.sxy[i] + s.sxz[i] * s.sxz[i] + s.syz[i] * s.syz[i];
        von_mises[i] = std::sqrt(1.5 * (normal + 2.0 * shear));
    }
    Hdf5File h5 = Hdf5File::create(file);
    h5.write_attribute<std::string>("/", "format", "tribosph snapshot");
    h5.write_attribute("/", "step", static_cast<std::int64_t>(whole.step));
    h5.write_attribute("/", "time_s", s.time);
    h5.write_attribute("/", "n_particles", static_cast<std::uint64_t>(n));
    const auto position = interleave(s.x, s.y, s.z);
    const auto velocity = interleave(s.vx, s.vy, s.vz);
    const auto force = interleave(r.fx_int, r.fy_int, r.fz_int);
    h5.write_dataset(kSnapshotPositions, position.data(), n, 3);
    h5.write_dataset("velocity_m_s", velocity.data(), n, 3);
    h5.write_dataset("body", as_int32(t.body));
    h5.write_dataset("layer", t.layer);
    h5.write_dataset("fixed", as_int32(t.fixed));
    h5.write_dataset("density_kg_m3", s.rho);
    h5.write_dataset("pressure_Pa", pressure);
    h5.write_dataset("internal_energy_J_kg", s.u);
    h5.write_dataset("S_xx_Pa", s.sxx);
    h5.write_dataset("S_yy_Pa", s.syy);
    h5.write_dataset("S_zz_Pa", s.szz);
    h5.write_dataset("S_xy_Pa", s.sxy);
    h5.write_dataset("S_xz_Pa", s.sxz);
    h5.write_dataset("S_yz_Pa", s.syz);
    h5.write_dataset("von_mises_Pa", von_mises);
    h5.write_dataset("interface_force_N", force.data(), n, 3);
    h5.close();
}

}  // namespace

SnapshotWriter::SnapshotWriter(fs::path dir, std::vector<SnapshotEntry> existing)
    : dir_(std::move(dir)), entries_(std::move(existing)) {}

std::string SnapshotWriter::file_name(long step) {
    return fmt::format("snapshot_{:06}.h5", step);
}

void SnapshotWriter::write(const integrate::Simulation& sim) {
    const Whole whole{sim.steps_done(), sim.gathered_state(), sim.gathered_tags(),
                      sim.gathered_rates()};
    if (!sim.comm().is_root()) return;
    io::create_directories(dir_);
    const std::string name = file_name(whole.step);
    replace_file_atomically(dir_ / name, [&](const fs::path& tmp) {
        write_snapshot_file(tmp, whole, sim.sph_model());
    });
    std::erase_if(entries_, [&](const SnapshotEntry& e) { return e.step == whole.step; });
    entries_.push_back({whole.step, whole.state.time, whole.state.size(), name});
    write_index();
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
                               h5.read_attribute<std::uint64_t>("/", "n_particles"), name});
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
