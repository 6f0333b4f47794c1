#include "sph/mixed_fields.hpp"

#include <utility>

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
    const std::pair<Field, const particles::Field*> always[] = {
        {mass, &tags.mass}, {h, &d.h},     {vol, &d.vol}, {txx, &d.txx}, {tyy, &d.tyy},
        {tzz, &d.tzz},      {txy, &d.txy}, {txz, &d.txz}, {tyz, &d.tyz}};
    const std::pair<Field, const particles::Field*> of_stresses[] = {{rho, &s.rho}, {c, &d.c}};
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
            for (const auto& [to, from] : always) fields_[to][i] = static_cast<float>((*from)[i]);
            if (stresses)
                for (const auto& [to, from] : of_stresses)
                    fields_[to][i] = static_cast<float>((*from)[i]);
        }
    }
    auto at = [&](Field f) { return fields_[f].data(); };
    return {at(x),    at(y),   at(z),   at(vx),  at(vy),  at(vz),  at(rho),
            at(mass), at(h),   at(c),   at(vol), at(txx), at(tyy), at(tzz),
            at(txy),  at(txz), at(tyz), at(ax),  at(ay),  at(az),  origins_.data()};
}

}  // namespace tribosph::sph
