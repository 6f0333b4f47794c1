#pragma once

// A simple-cubic block of one body for the neighbour-list and SPH-rate tests of the periodic
// boundaries (test_periodic_y.cpp, test_periodic_x.cpp).

#include <cstddef>

#include "particles/particle_state.hpp"

namespace tribosph::test {

struct LatticeBlock {
    particles::ParticleState state;
    particles::ParticleTags tags;
};

/// nx × ny × nz particles of lattice spacing `a` at ((i + ½) a, (j + ½) a, (k + ½) a),
/// iron-like (ρ = 7860 kg/m³, m = ρ a³, u = 1e4 J/kg), with a shear flow v_x = 2 (k + ½) m/s.
/// In row-major order (x fastest), or, with `cubes` (nx, ny, nz even), in 2 × 2 × 2 cubes of 8
/// consecutive particles, as the model's Morton order gives (each cube one full cluster).
inline LatticeBlock lattice_block(int nx, int ny, int nz, double a, bool cubes = false) {
    LatticeBlock b;
    const std::size_t n = static_cast<std::size_t>(nx) * ny * nz;
    b.state.resize(n);
    b.tags.mass.assign(n, 7860.0 * a * a * a);
    b.tags.body.assign(n, particles::Body::substrate);
    b.tags.fixed.assign(n, 0);
    b.tags.own_all();
    const int step = cubes ? 2 : 1;
    std::size_t idx = 0;
    for (int k0 = 0; k0 < nz; k0 += step)
        for (int j0 = 0; j0 < ny; j0 += step)
            for (int i0 = 0; i0 < nx; i0 += step)
                for (int dk = 0; dk < step; ++dk)
                    for (int dj = 0; dj < step; ++dj)
                        for (int di = 0; di < step; ++di, ++idx) {
                            const int i = i0 + di, j = j0 + dj, k = k0 + dk;
                            b.state.x[idx] = (i + 0.5) * a;
                            b.state.y[idx] = (j + 0.5) * a;
                            b.state.z[idx] = (k + 0.5) * a;
                            b.state.rho[idx] = 7860.0;
                            b.state.u[idx] = 1e4;
                            b.state.vx[idx] = 2.0 * (k + 0.5);
                        }
    return b;
}

}  // namespace tribosph::test
