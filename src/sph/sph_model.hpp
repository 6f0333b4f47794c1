#pragma once

#include <array>

#include "particles/particle_state.hpp"
#include "particles/periodic_box.hpp"
#include "sph/sph_params.hpp"

namespace tribosph::config {
struct Config;
}
namespace tribosph::model {
struct CgModel;
}

namespace tribosph::sph {

enum class Eos { ideal_gas, linear };
enum class PairSmoothing { mean_h, mean_kernel };

/// One body's solid in SI units: μ of eq. (7), ρ0, and its equation of state.
struct BodyMaterial {
    double shear_modulus;  ///< μ [Pa]
    double rho0;           ///< [kg/m³]
    double bulk_modulus;   ///< K [Pa] of eos = linear
    Eos eos;
};

/// The SPH constants in SI units, derived once from [sph] and each body's material.
struct SphModel {
    std::array<BodyMaterial, 2> body;  ///< particles::Body order: substrate, slider
    double eta;                        ///< η
    double kappa;                      ///< truncation radius in h
    double av_A, av_B, av_eps;
    double h_cr;
    PairSmoothing smoothing;
    double continuity_sign;  ///< +1 standard (v_i − v_j)·∇W, −1 as printed
    double viscosity_sign;  ///< +1: −Π in the bracket of (2)–(3) (standard), −1: +Π as printed
    bool cross_body;
    /// run.precision = "mixed": the pair passes (1)–(9) in single precision, their sums in
    /// double (sph::MixedPairs); everything else double either way.
    bool mixed_precision = false;
    particles::PeriodicBox periodic;  ///< set from the geometry: model.periodic_x, _y

    /// Both bodies of one solid: μ and ρ0 as given, [sph]'s equation of state and K.
    static SphModel from(const SphParams& p, double shear_modulus_GPa, double density_g_cm3);
    /// The run's model: each body's material ([slider], [substrate]; the [material] section's
    /// body with sph.eos and sph.bulk_modulus_GPa, a named or own material with its K and, by
    /// default, the linear equation of state).
    static SphModel from(const config::Config& config, const model::CgModel& cg);

    const BodyMaterial& of(particles::Body b) const { return body[static_cast<std::size_t>(b)]; }
};

}  // namespace tribosph::sph
