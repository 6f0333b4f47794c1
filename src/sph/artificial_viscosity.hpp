#pragma once

#include "sph/lanes.hpp"

namespace tribosph::sph {

/// Monaghan artificial viscosity, paper eq. (5):
///   Π_ij = (−A c̄_ij μ_ij + B μ_ij²) / ρ̄_ij  for v_ij·r_ij ≤ 0, else 0,
///   μ_ij = h_ij v_ij·r_ij / (r² + ε h_ij²),  c̄ = (c_i + c_j)/2,  ρ̄ = (ρ_i + ρ_j)/2.
/// `vr` = v_ij·r_ij, `r2` = r², `h` = h_ij. Symmetric in i, j; Π ≥ 0. Branch-free, so that it
/// vectorises inside the pair loop.
struct ArtificialViscosity {
    double A, B, eps;

    /// T = double or Lanes, or FloatLanes (A, B, ε rounded to float).
    template <class T>
    [[gnu::always_inline]] T operator()(T vr, T r2, T h, T c_i, T c_j, T rho_i, T rho_j) const {
        using E = element_of<T>;
        const E a = static_cast<E>(A), b = static_cast<E>(B), e = static_cast<E>(eps);
        // With D = r² + ε h² and μ = h vr / D: Π = h vr (B h vr − A c̄ D) / (D² ρ̄), one
        // division instead of two.
        const T d = r2 + e * h * h;
        const T hv = h * vr;
        const T pi =
            hv * (b * hv - a * E(0.5) * (c_i + c_j) * d) / (d * d * (0.5 * (rho_i + rho_j)));
        return where(vr < E(0), pi, splat<T>(0.0));
    }
};

}  // namespace tribosph::sph
