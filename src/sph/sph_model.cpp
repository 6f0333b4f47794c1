#include "sph/sph_model.hpp"

namespace tribosph::sph {

SphModel SphModel::from(const SphParams& p, double shear_modulus_GPa, double density_g_cm3) {
    SphModel m{};
    m.shear_modulus = shear_modulus_GPa * 1e9;
    m.eta = p.eta;
    m.kappa = p.cutoff_h;
    m.av_A = p.av_A;
    m.av_B = p.av_B;
    m.av_eps = p.av_eps;
    m.h_cr = p.h_cr;
    m.rho0 = density_g_cm3 * 1e3;
    m.bulk_modulus = p.bulk_modulus_GPa * 1e9;
    m.eos = p.eos == "linear" ? Eos::linear : Eos::ideal_gas;
    m.smoothing =
        p.pair_smoothing == "mean_kernel" ? PairSmoothing::mean_kernel : PairSmoothing::mean_h;
    m.continuity_sign = p.continuity_form == "as_printed" ? -1.0 : 1.0;
    m.viscosity_sign = p.viscosity_form == "as_printed" ? -1.0 : 1.0;
    m.cross_body = p.cross_body;
    return m;
}

}  // namespace tribosph::sph
