#include "model/lattice_builder.hpp"

namespace tribosph::model {

void build_lattice(const CgModel& cg, const ModelParams& params, particles::ParticleState& state,
                   particles::ParticleTags& tags) {
    using particles::Body;
    const std::size_t n = static_cast<std::size_t>(cg.n_cg);
    state.resize(n);
    tags = particles::ParticleTags{};
    tags.mass.assign(n, cg.m_cg_kg);
    tags.body.resize(n);
    tags.layer.resize(n);
    tags.fixed.assign(n, 0);
    const double a = cg.a_cg_m;
    const double slider_z0 = (static_cast<double>(cg.substrate.cells[2]) - 0.5 + params.gap_a_cg) * a;
    const double slider_x0 = params.slider_x_offset_um * 1e-6 + 0.5 * a;

    std::size_t idx = 0;
    auto place = [&](const BodyLattice& lat, Body body, double x_start, double z_start) {
        for (long k = 0; k < lat.cells[2]; ++k)
            for (long j = 0; j < lat.cells[1]; ++j)
                for (long i = 0; i < lat.cells[0]; ++i, ++idx) {
                    state.x[idx] = x_start + static_cast<double>(i) * a;
                    state.y[idx] = (static_cast<double>(j) + 0.5) * a;
                    state.z[idx] = z_start + static_cast<double>(k) * a;
                    tags.body[idx] = body;
                    tags.layer[idx] = static_cast<std::int32_t>(k);
                    const auto id = static_cast<std::uint32_t>(idx);
                    if (body == Body::substrate) {
                        if (k < params.fixed_substrate_layers) tags.fixed[idx] = 1;
                        if (k == lat.cells[2] - 1) tags.substrate_top.push_back(id);
                    } else {
                        if (k == 0) tags.slider_bottom.push_back(id);
                        if (k == lat.cells[2] - 1) tags.slider_top.push_back(id);
                    }
                }
    };
    place(cg.substrate, Body::substrate, 0.5 * a, 0.5 * a);
    place(cg.slider, Body::slider, slider_x0, slider_z0);
    tags.x0 = state.x;
    tags.y0 = state.y;
    tags.z0 = state.z;
}

}  // namespace tribosph::model
