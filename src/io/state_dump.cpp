#include "io/state_dump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/file_output.hpp"
#include "io/output_file.hpp"
#include "particles/particle_fields.hpp"

namespace tribosph::io {
namespace {

/// A row as sent to rank 0: global id, body, layer, fixed, then the 14 evolved fields.
constexpr std::size_t kWidth = 4 + 14;

std::string csv_row(const double* r) {
    return fmt::format(
        "{},{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
        "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
        static_cast<std::uint64_t>(r[0]),
        r[1] == static_cast<double>(particles::Body::slider) ? "slider" : "substrate",
        static_cast<std::int32_t>(r[2]), static_cast<int>(r[3]), r[4], r[5], r[6], r[7], r[8], r[9],
        r[10], r[11], r[12], r[13], r[14], r[15], r[16], r[17]);
}

}  // namespace

void write_state_csv(const std::filesystem::path& file, const particles::ParticleState& s,
                     const particles::ParticleTags& tags, const parallel::Communicator& comm,
                     std::size_t chunk_rows) {
    chunk_rows = std::max<std::size_t>(1, chunk_rows);
    const auto mine = static_cast<std::uint64_t>(
        std::count(tags.owned.begin(), tags.owned.end(), std::uint8_t{1}));
    const std::uint64_t n = comm.sum(mine);
    replace_file_atomically(
        file,
        [&](const std::filesystem::path& tmp) {
            std::optional<OutputFile> out;  // on rank 0
            write_on_every_rank(comm, [&] {
                if (!comm.is_root()) return;
                out.emplace(tmp, OutputFile::Mode::truncate);
                out->write(fmt::format("# time_s = {:.17g}\n"
                                       "id,body,layer,fixed,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,"
                                       "rho_kg_m3,u_J_kg,Sxx_Pa,Syy_Pa,Szz_Pa,Sxy_Pa,Sxz_Pa,"
                                       "Syz_Pa\n",
                                       s.time),
                           "write");
            });
            std::vector<double> rows;
            std::size_t i = 0;  // the next local particle (ascending global id)
            for (std::uint64_t first = 0; first < n; first += chunk_rows) {
                const std::uint64_t end = std::min<std::uint64_t>(n, first + chunk_rows);
                rows.clear();
                for (; i < tags.gid.size() && tags.gid[i] < end; ++i) {
                    if (!tags.owned[i]) continue;
                    rows.insert(
                        rows.end(),
                        {static_cast<double>(tags.gid[i]), static_cast<double>(tags.body[i]),
                         static_cast<double>(tags.layer[i]), static_cast<double>(tags.fixed[i])});
                    particles::for_each_field(s, [&](const auto& v) { rows.push_back(v[i]); });
                }
                write_on_every_rank(comm, [&] {
                    const std::vector<double> all = comm.gather_to_root(rows);
                    if (!comm.is_root()) return;
                    if (all.size() != (end - first) * kWidth)
                        throw std::logic_error("write_state_csv: a row is missing or twice");
                    std::vector<const double*> by_id(end - first);
                    for (std::size_t k = 0; k < all.size(); k += kWidth)
                        by_id[static_cast<std::size_t>(all[k]) - first] = &all[k];
                    std::string text;
                    for (const double* r : by_id) text += csv_row(r);
                    out->write(text, fmt::format("write the rows from id {}", first));
                });
            }
            write_on_every_rank(comm, [&] {
                if (out) out->close();
            });
        },
        comm);
}

}  // namespace tribosph::io
