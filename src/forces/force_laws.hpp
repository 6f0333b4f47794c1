#pragma once

#include <array>
#include <cmath>

namespace tribosph::forces {

using Vec3 = std::array<double, 3>;

/// Dissipation force, paper eq. (10): F = −m γ_dis (v − V_dis x̂), with V_dis = V on slider
/// particles and 0 on substrate particles.
inline Vec3 dissipation_force(double mass, double gamma, double v_dis, double vx, double vy,
                              double vz) {
    return {-mass * gamma * (vx - v_dis), -mass * gamma * vy, -mass * gamma * vz};
}

/// Prandtl–Tomlinson spring, paper eq. (11): F = K (x0 + V t − x, y0 − y, z0 − z).
inline Vec3 pt_spring_force(double K, double drive_offset, double x0, double y0, double z0,
                            double x, double y, double z) {
    return {K * (x0 + drive_offset - x), K * (y0 - y), K * (z0 - z)};
}

/// Interface spring, paper eq. (12), force on i from j for 0 < r < h:
///   F^α = −k_α (r − h) r_ij^α / r   (repulsive, zero at r = h), and −F on j; 0 otherwise.
/// `k` = (k_x, k_y, k_z); anisotropic in general, so the force is not central unless k_x = k_y =
/// k_z.
inline Vec3 interface_spring_force(const Vec3& k, double h, double dx, double dy, double dz) {
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (!(r > 0.0) || r >= h) return {0.0, 0.0, 0.0};
    const double s = -(r - h) / r;
    return {k[0] * s * dx, k[1] * s * dy, k[2] * s * dz};
}

}  // namespace tribosph::forces
