#pragma once

#include <type_traits>

#include "particles/particle_state.hpp"

namespace tribosph::particles {

// Visitors over the per-particle arrays of each struct (f is called with each std::vector), so
// that resizing, selecting, migrating and writing particles never misses a field. A field
// added to a struct must be added to its visitor (tests/parallel checks the counts).

/// The 14 evolved fields of ParticleState (not the time).
template <class State, class F>
requires std::is_same_v<std::remove_const_t<State>, ParticleState>
void for_each_field(State& s, F&& f) {
    f(s.x), f(s.y), f(s.z), f(s.vx), f(s.vy), f(s.vz), f(s.rho), f(s.u);
    f(s.sxx), f(s.syy), f(s.szz), f(s.sxy), f(s.sxz), f(s.syz);
}

/// The fields the leapfrog kicks (all of ParticleState but the positions).
template <class State, class F>
requires std::is_same_v<std::remove_const_t<State>, ParticleState>
void for_each_kicked_field(State& s, F&& f) {
    f(s.vx), f(s.vy), f(s.vz), f(s.rho), f(s.u);
    f(s.sxx), f(s.syy), f(s.szz), f(s.sxy), f(s.sxz), f(s.syz);
}

/// The per-particle tags (not the layer index lists, which are derived from them).
template <class Tags, class F>
requires std::is_same_v<std::remove_const_t<Tags>, ParticleTags>
void for_each_field(Tags& t, F&& f) {
    f(t.gid), f(t.owned), f(t.mass), f(t.x0), f(t.y0), f(t.z0), f(t.body), f(t.layer), f(t.fixed);
    f(t.surface);
}

template <class Derived, class F>
requires std::is_same_v<std::remove_const_t<Derived>, DerivedFields>
void for_each_field(Derived& d, F&& f) {
    f(d.h), f(d.p), f(d.c), f(d.vol), f(d.txx), f(d.tyy), f(d.tzz), f(d.txy), f(d.txz), f(d.tyz);
    f(d.ax_stress), f(d.ay_stress), f(d.az_stress);
    f(d.ax_visc), f(d.ay_visc), f(d.az_visc);
}

template <class R, class F>
requires std::is_same_v<std::remove_const_t<R>, Rates>
void for_each_field(R& r, F&& f) {
    f(r.drho), f(r.du), f(r.du_visc), f(r.ax), f(r.ay), f(r.az);
    f(r.dsxx), f(r.dsyy), f(r.dszz), f(r.dsxy), f(r.dsxz), f(r.dsyz);
    f(r.fx_int), f(r.fy_int), f(r.fz_int);
    f(r.du_start);
}

}  // namespace tribosph::particles
