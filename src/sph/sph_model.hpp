#pragma once

#include "particles/periodic_box.hpp"
#include "sph/sph_params.hpp"

namespace tribosph::sph {

enum class Eos { ideal_gas, linear };
enum class PairSmoothing { mean_h, mean_kernel };

/// The SPH constants in SI units, derived once from [sph] and [material].
struct SphModel {
    double shear_modulus;  ///< μ [Pa]
    double eta;            ///< η
    double kappa;          ///< truncation radius in h
    double av_A, av_B, av_eps;
    double h_cr;
    double rho0;          ///< [kg/m³]
    double bulk_modulus;  ///< [Pa], eos = linear
    Eos eos;
    PairSmoothing smoothing;
    double continuity_sign;  ///< +1 standard (v_i − v_j)·∇W, −1 as printed
    double viscosity_sign;  ///< +1: −Π in the bracket of (2)–(3) (standard), −1: +Π as printed
    bool cross_body;
    particles::PeriodicBox periodic;  ///< set from the geometry: model.periodic_x, _y

    static SphModel from(const SphParams& p, double shear_modulus_GPa, double density_g_cm3);
};

}  // namespace tribosph::sph
