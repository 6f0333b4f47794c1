#pragma once

#include <array>

namespace tribosph::sph {

/// Symmetric tensor components in the order xx, yy, zz, xy, xz, yz.
using Sym6 = std::array<double, 6>;
/// Full 3×3 tensor, row-major: G[3*α + β].
using Mat9 = std::array<double, 9>;

/// Hooke's law with the Jaumann rotation, paper eq. (7):
///   dS^αβ/dt = 2μ(ε̇^αβ − ⅓ δ^αβ ε̇^γγ) + S^αγ R^βγ + S^γβ R^αγ,
/// with the strain rate (8) ε̇ = ½(G + Gᵀ) and rotation rate (9) R = ½(G − Gᵀ) built from the
/// velocity gradient estimate G^αβ = Σ_j (m_j/ρ_j)(v_j^α − v_i^α) ∇_i^β W_ij.
/// The result is symmetric and traceless when S is.
inline Sym6 deviatoric_stress_rate(const Mat9& G, const Sym6& S, double mu) {
    double e[3][3], R[3][3], s[3][3];
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            e[a][b] = 0.5 * (G[3 * a + b] + G[3 * b + a]);
            R[a][b] = 0.5 * (G[3 * a + b] - G[3 * b + a]);
        }
    s[0][0] = S[0], s[1][1] = S[1], s[2][2] = S[2];
    s[0][1] = s[1][0] = S[3];
    s[0][2] = s[2][0] = S[4];
    s[1][2] = s[2][1] = S[5];
    const double trace = (e[0][0] + e[1][1] + e[2][2]) / 3.0;
    auto rate = [&](int a, int b) {
        double rot = 0;
        for (int g = 0; g < 3; ++g) rot += s[a][g] * R[b][g] + s[g][b] * R[a][g];
        return 2.0 * mu * (e[a][b] - (a == b ? trace : 0.0)) + rot;
    };
    return {rate(0, 0), rate(1, 1), rate(2, 2), rate(0, 1), rate(0, 2), rate(1, 2)};
}

/// Rotation rate R^αβ of eq. (9) from the velocity-gradient estimate G.
inline Mat9 rotation_rate(const Mat9& G) {
    Mat9 R{};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) R[3 * a + b] = 0.5 * (G[3 * a + b] - G[3 * b + a]);
    return R;
}

}  // namespace tribosph::sph
