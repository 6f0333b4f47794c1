#include "sph/mixed_fields.hpp"

#include "particles/parallel_threshold.hpp"

namespace tribosph::sph {

PairInputs<float> MixedFields::fill(const particles::ParticleState& s,
                                    const particles::ParticleTags& tags,
                                    const particles::DerivedFields& d, const particles::Rates& r,
                                    const neighbors::VerletList& list, bool stresses,
                                    bool accelerations) {
    const std::size_t n = s.size(), clusters = list.cluster_count();
    for (auto& f : fields_) f.resize(n);
    origins_.resize(clusters);
    const particles::Field* vectors[9] = {&s.x,  &s.y,  &s.z,  &s.vx, &s.vy,
                                          &s.vz, &r.ax, &r.ay, &r.az};
    const int vector_count = accelerations ? 9 : 6;
    const particles::Field* scalars[] = {&s.rho, &tags.mass, &d.h,   &d.c,   &d.vol, &d.txx,
                                         &d.tyy, &d.tzz,     &d.txy, &d.txz, &d.tyz};
#pragma omp parallel if (n >= particles::parallel_threshold)
    {
#pragma omp for schedule(static)
        for (std::size_t c = 0; c < clusters; ++c) {
            const std::size_t first = list.cluster(static_cast<std::uint32_t>(c)).first;
            for (int a = 0; a < 9; ++a)
                origins_[c].of[a] = a < vector_count ? (*vectors[a])[first] : 0.0;
        }
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            const ClusterOrigin& o = origins_[list.cluster_of(i)];
            for (int a = 0; a < vector_count; ++a)
                fields_[x + a][i] = static_cast<float>((*vectors[a])[i] - o.of[a]);
            for (std::size_t f = 0; f < std::size(scalars); ++f) {
                const bool read = stresses || (rho + f != rho && rho + f != c);  // ρ, c: stresses
                if (read) fields_[rho + f][i] = static_cast<float>((*scalars[f])[i]);
            }
        }
    }
    auto at = [&](Field f) { return fields_[f].data(); };
    return {at(x),    at(y),   at(z),   at(vx),  at(vy),  at(vz),  at(rho),
            at(mass), at(h),   at(c),   at(vol), at(txx), at(tyy), at(tzz),
            at(txy),  at(txz), at(tyz), at(ax),  at(ay),  at(az),  origins_.data()};
}

}  // namespace tribosph::sph
