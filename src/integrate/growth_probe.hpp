#pragma once

#include <string>

#include "config/config.hpp"

namespace tribosph::integrate {

/// Growth of the integrators' numerical error on the solid's own waves (SPEC §5): a small
/// elastic system with a random velocity perturbation, nothing else acting, so that any growth
/// of the perturbation's energy is the scheme's. Used by tests/integrate/test_growth_factor.cpp
/// and bench/stability/growth_map.cpp.

/// Two free 6 × 6 × 6 cubes at N_l = 3000 (a slider beside a substrate of the same size):
/// nothing fixed, no drive, dissipation, interface springs, load or artificial viscosity, the
/// paper's EOS with u0 = 0 (p = 0: the waves are held by the shear modulus). The SPH operator
/// then conserves energy exactly; `integrator` and `courant` (on the longitudinal wave) set the
/// scheme.
config::Config free_block_config(const std::string& integrator, double courant);

/// Leaves the SPH solids alone in `c`: nothing fixed, no drive springs (11), no dissipation
/// (10), no interface springs (12), no load, the slider at rest: what the conservation tests
/// and the growth probe integrate.
void free_the_bodies(config::Config& c);

struct Growth {
    /// Amplitude growth per step, g = (E_end / E_mid)^{1/(2 (n_end − n_mid))}, over the second
    /// half of the run (after the fastest-growing mode has come to dominate).
    double per_step = 0;
    double max_energy_ratio = 0;  ///< max over the run of E(n) / E(0)
    long steps = 0;               ///< steps run (fewer than asked if it blew up)
    bool blew_up = false;         ///< the energy grew by 1e6 (the run stops there)
};

/// Runs `config` for up to `steps` steps from rest plus a random velocity perturbation of
/// `amplitude_m_s` per component (seeded), measuring the total energy Σ m (v²/2 + u).
Growth measure_growth(const config::Config& config, long steps, double amplitude_m_s = 1e-3,
                      unsigned seed = 11);

}  // namespace tribosph::integrate
