#pragma once

#include <algorithm>
#include <cmath>

#include "sph/fast_cbrt.hpp"
#include "sph/sph_model.hpp"

namespace tribosph::sph {

struct PressureAndSoundSpeed {
    double p;
    double c;
};

/// Equation of state (SPEC §3) of a particle of `body`. Paper: p = (h_cr − 1) ρ u,
/// c = sqrt(max(h_cr p / ρ, 0)) (never NaN for u < 0). Option "linear": p = K (ρ/ρ0 − 1),
/// c = sqrt(K/ρ), with the body's K and ρ0.
inline PressureAndSoundSpeed equation_of_state(const SphModel& m, particles::Body body, double rho,
                                               double u) {
    const BodyMaterial& b = m.of(body);
    if (b.eos == Eos::linear)
        return {b.bulk_modulus * (rho / b.rho0 - 1.0), std::sqrt(b.bulk_modulus / rho)};
    const double p = (m.h_cr - 1.0) * rho * u;
    return {p, std::sqrt(std::max(m.h_cr * p / rho, 0.0))};
}

/// Smoothing length h_i = η (m_i/ρ_i)^{1/3} (paper, below eq. 4); T = double or Lanes (the
/// cube root vectorises).
template <class T>
[[gnu::always_inline]] inline T smoothing_length(const SphModel& m, T mass, T rho) {
    return m.eta * fast_cbrt_positive(mass / rho);
}

}  // namespace tribosph::sph
