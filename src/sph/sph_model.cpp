#include "sph/sph_model.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "config/config.hpp"
#include "config/config_error.hpp"
#include "model/cg_model.hpp"

namespace tribosph::sph {
namespace {

Eos eos_of(const std::string& name) {
    return name == "linear" ? Eos::linear : Eos::ideal_gas;
}

/// The [sph] constants that both bodies share.
SphModel shared(const SphParams& p) {
    SphModel m{};
    m.eta = p.eta;
    m.kappa = p.cutoff_h;
    m.av_A = p.av_A;
    m.av_B = p.av_B;
    m.av_eps = p.av_eps;
    m.h_cr = p.h_cr;
    m.smoothing =
        p.pair_smoothing == "mean_kernel" ? PairSmoothing::mean_kernel : PairSmoothing::mean_h;
    m.continuity_sign = p.continuity_form == "as_printed" ? -1.0 : 1.0;
    m.viscosity_sign = p.viscosity_form == "as_printed" ? -1.0 : 1.0;
    m.cross_body = p.cross_body;
    return m;
}

}  // namespace

SphModel SphModel::from(const SphParams& p, double shear_modulus_GPa, double density_g_cm3) {
    SphModel m = shared(p);
    const BodyMaterial solid{shear_modulus_GPa * 1e9, density_g_cm3 * 1e3, p.bulk_modulus_GPa * 1e9,
                             eos_of(p.eos)};
    m.body = {solid, solid};
    return m;
}

SphModel SphModel::from(const config::Config& config, const model::CgModel& cg) {
    SphModel m = shared(config.sph);
    const model::BodyParams* params[2] = {&config.substrate, &config.slider};
    const model::BodyModel* bodies[2] = {&cg.substrate, &cg.slider};
    for (std::size_t b = 0; b < 2; ++b) {
        const model::BodyModel& body = *bodies[b];
        const std::string& eos = params[b]->eos;
        const std::string chosen =
            eos != "auto" ? eos : (body.material_section ? config.sph.eos : "linear");
        m.body[b] = {body.material.shear_modulus_GPa * 1e9, body.rho0,
                     body.material.bulk_modulus_GPa * 1e9, eos_of(chosen)};
    }
    m.mixed_precision = config.run.precision == "mixed";
    // In single precision the kernel gradient (∝ h⁻⁵) and the viscosity's denominator (∝ h⁴)
    // stay well inside float's range (1e±38) for h ≥ 1e-7 m
    constexpr double smallest_mixed_h_m = 1e-7;
    const double h0 = std::min(cg.substrate.h0_m, cg.slider.h0_m);
    if (m.mixed_precision && h0 < smallest_mixed_h_m)
        throw config::ConfigError(fmt::format(
            "run.precision = \"mixed\": the smoothing length h0 = {:.3g} m is below "
            "{:g} m, where single precision's kernel gradients and viscosity terms leave its "
            "range; allowed: \"double\" at this scale (or a larger model.n_l)",
            h0, smallest_mixed_h_m));
    return m;
}

}  // namespace tribosph::sph
