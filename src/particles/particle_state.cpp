#include "particles/particle_state.hpp"

namespace tribosph::particles {

void ParticleState::resize(std::size_t n) {
    for (auto* f : {&x, &y, &z, &vx, &vy, &vz, &rho, &u, &sxx, &syy, &szz, &sxy, &sxz, &syz})
        f->assign(n, 0.0);
}

void DerivedFields::resize(std::size_t n) {
    for (auto* f : {&h, &p, &c, &vol, &txx, &tyy, &tzz, &txy, &txz, &tyz}) f->assign(n, 0.0);
}

void Rates::resize(std::size_t n) {
    for (auto* f : {&drho, &du, &du_visc, &ax, &ay, &az, &dsxx, &dsyy, &dszz, &dsxy, &dsxz, &dsyz,
                    &fx_int, &fy_int, &fz_int})
        f->assign(n, 0.0);
}

}  // namespace tribosph::particles
