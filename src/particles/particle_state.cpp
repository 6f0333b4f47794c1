#include "particles/particle_state.hpp"

#include <numeric>

#include "particles/particle_fields.hpp"

namespace tribosph::particles {

void ParticleState::resize(std::size_t n) {
    for_each_field(*this, [n](auto& f) { f.assign(n, 0.0); });
}

void ParticleTags::own_all() {
    gid.resize(mass.size());
    std::iota(gid.begin(), gid.end(), std::uint32_t{0});
    owned.assign(mass.size(), 1);
    surface.resize(mass.size(), 0);  // hand-built tags: no surface unless set
}

void DerivedFields::resize(std::size_t n) {
    for_each_field(*this, [n](auto& f) { f.assign(n, 0.0); });
}

void Rates::resize(std::size_t n) {
    for_each_field(*this, [n](auto& f) { f.assign(n, 0.0); });
}

}  // namespace tribosph::particles
