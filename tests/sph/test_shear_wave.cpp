// A transverse (shear) pulse in an elastic SPH block travels at c_s = sqrt(μ/ρ0) (paper eq. 7
// with eqs. 1–3, 8–9; SPEC §3), integrated with the kick–drift–kick leapfrog of SPEC §5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "pulse_block.hpp"
#include "sph/sph_params.hpp"

namespace sph = tribosph::sph;

static constexpr double kA = 3000 * 2.85e-10;  // a_CG at N_l = 3000
static constexpr double kMass = 2.0 * 3000.0 * 3000.0 * 3000.0 * 55.845e-3 / 6.02214076e23;
static constexpr double kRho0 = 7860.0;
static constexpr double kMu = 52.5e9;

// A block of 36 × 28 × 10 CG cells, one body: a plate with free z faces, which are
// traction-free for a plane shear wave running along x polarised along y (the plate's
// non-dispersive SH0 mode, speed c_s). The y faces are not (σ_xy ≠ 0 there) and launch
// disturbances inwards, so the block is wide in y and the pulse is read on the central columns,
// 13.5 a from them. With the paper's EOS and u0 = 0 there is no bulk stiffness (p = 0), so
// longitudinal disturbances travel at sqrt(4/3) c_s.
static tribosph::testing::BlockSpec paper_block() {
    tribosph::testing::BlockSpec b;
    b.a = kA, b.mass = kMass, b.rho0 = kRho0;
    // The paper's EOS with u0 = 0: p = 0, the pulse is held by the shear modulus alone.
    b.model = sph::SphModel::from(sph::SphParams{}, kMu * 1e-9, kRho0 * 1e-3);
    return b;
}

TEST(ShearWave, TransversePulseTravelsAtTheShearSpeed) {
    const double c_s = std::sqrt(kMu / kRho0);  // 2584 m/s
    // Pulse width 2.5 a; fitted while the right-going peak travels from 4 a to 10 a, i.e. after
    // the two halves have separated and before the left half reaches the x = 0 end or the
    // disturbance from the y faces (at <= 1.15 c_s) reaches the centre columns 13.5 a away.
    const auto r = tribosph::testing::run_pulse(paper_block(), false, c_s, 2.5, 4.0, 10.0);
    std::printf(
        "[ shear ] %d steps of %.4g s; peak %.3f a (v %.3f) -> %.3f a (v %.3f); speed %.1f m/s "
        "vs sqrt(mu/rho0) = %.1f m/s (%+.2f %%), fit residual %.3f a\n",
        r.steps, r.dt, r.x_first / kA, r.v_first, r.x_last / kA, r.v_last, r.speed, c_s,
        100 * (r.speed / c_s - 1), r.rms_residual / kA);
    EXPECT_NEAR(r.speed / c_s, 1.0, 0.05);
    EXPECT_LT(r.rms_residual, 0.1 * kA);  // the peak moves at a steady speed
    // Half the initial amplitude travels each way (less some dispersion of the short pulse).
    EXPECT_NEAR(r.v_first, 0.5, 0.1);
    EXPECT_NEAR(r.v_last, 0.5, 0.1);
}
