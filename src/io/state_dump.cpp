#include "io/state_dump.hpp"

#include <fmt/format.h>

#include <string>

#include "io/file_output.hpp"

namespace tribosph::io {

void write_state_csv(const std::filesystem::path& file, const particles::ParticleState& s,
                     const particles::ParticleTags& tags) {
    std::string out = fmt::format("# time_s = {:.17g}\n", s.time);
    out +=
        "id,body,layer,fixed,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,rho_kg_m3,u_J_kg,Sxx_Pa,Syy_Pa,Szz_"
        "Pa,"
        "Sxy_Pa,Sxz_Pa,Syz_Pa\n";
    for (std::size_t i = 0; i < s.size(); ++i) {
        out += fmt::format(
            "{},{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
            "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
            i, tags.is_slider(i) ? "slider" : "substrate", tags.layer[i], int(tags.fixed[i]),
            s.x[i], s.y[i], s.z[i], s.vx[i], s.vy[i], s.vz[i], s.rho[i], s.u[i], s.sxx[i], s.syy[i],
            s.szz[i], s.sxy[i], s.sxz[i], s.syz[i]);
    }
    write_file_atomically(file, out);
}

}  // namespace tribosph::io
