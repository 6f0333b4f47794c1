// Wave speeds of three of the library's metals (configs/materials.toml: bcc Fe, fcc Cu and fcc
// Al, each body's material with the linear equation of state it gets by default): a block of
// each, coarse-grained at N_l = 3000 through the run's own path (model::build_cg_model,
// sph::SphModel::from), carries a longitudinal pulse at c_L = sqrt((K + 4μ/3)/ρ0) and a shear
// pulse at c_s = sqrt(μ/ρ0). The pulse is 2.5 a_CG wide (Gaussian), a few particles per
// wavelength, where the SPH kernel's dispersion slows the peak: measured −0.1 … −0.5 % (c_L) and
// −1.5 … −1.8 % (c_s, the plate's SH0 mode) for the three; the tolerance is 3 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "config/config.hpp"
#include "model/cg_model.hpp"
#include "pulse_block.hpp"

namespace tribosph {
namespace {

/// A block of `name` (both bodies of the configuration made of it, the substrate's numbers
/// used): a_CG, M_CG, ρ0 and the SPH model of the run.
testing::BlockSpec metal_block(const std::string& name, bool uniaxial) {
    config::Config c;
    c.slider.material.name = c.substrate.material.name = name;
    const model::Material m = *model::find_material(name);
    const double a_cg_um = 3000 * m.a_angstrom * 1e-4;
    c.model.substrate_um = {60 * a_cg_um, 20 * a_cg_um, 10 * a_cg_um};
    c.model.slider_um = {20 * a_cg_um, 20 * a_cg_um, 10 * a_cg_um};
    const model::CgModel cg = model::build_cg_model(c);
    testing::BlockSpec b;
    b.a = cg.substrate.a_cg_m, b.mass = cg.substrate.m_cg_kg, b.rho0 = cg.substrate.rho0;
    b.model = sph::SphModel::from(c, cg);
    b.uniaxial = uniaxial;
    EXPECT_EQ(b.model.body[0].eos, sph::Eos::linear) << name;  // a named metal's default
    return b;
}

class ElasticWaves : public ::testing::TestWithParam<const char*> {};

TEST_P(ElasticWaves, LongitudinalAndShearPulsesTravelAtTheMaterialsSpeeds) {
    const std::string name = GetParam();
    const model::Material m = *model::find_material(name);
    const double rho0 = m.density_g_cm3 * 1e3, mu = m.shear_modulus_GPa * 1e9,
                 K = m.bulk_modulus_GPa * 1e9;
    const double c_l = std::sqrt((K + 4.0 / 3.0 * mu) / rho0), c_s = std::sqrt(mu / rho0);
    // Longitudinal: uniaxial strain (transverse velocities held), so that the pulse is the bulk
    // wave, not the plate's slower one; shear: the plate's SH0 mode (free z faces).
    const auto l = testing::run_pulse(metal_block(name, true), true, c_l, 2.5, 4.0, 10.0);
    const auto s = testing::run_pulse(metal_block(name, false), false, c_s, 2.5, 4.0, 10.0);
    std::printf(
        "[ waves ] %s: c_L %.1f m/s against %.1f (%+.2f %%), c_s %.1f against %.1f (%+.2f %%)\n",
        name.c_str(), l.speed, c_l, 100 * (l.speed / c_l - 1), s.speed, c_s,
        100 * (s.speed / c_s - 1));
    EXPECT_NEAR(l.speed / c_l, 1.0, 0.03);
    EXPECT_NEAR(s.speed / c_s, 1.0, 0.03);
    const double a = 3000 * m.a_angstrom * 1e-10;
    EXPECT_LT(l.rms_residual, 0.1 * a);  // steady speeds
    EXPECT_LT(s.rms_residual, 0.1 * a);
    // The two are told apart: c_L / c_s = sqrt(K/μ + 4/3) is 1.85 (Fe) to 2.62 (Au).
    EXPECT_GT(l.speed / s.speed, 1.5);
}

INSTANTIATE_TEST_SUITE_P(Library, ElasticWaves, ::testing::Values("Fe", "Cu", "Al"));

}  // namespace
}  // namespace tribosph
