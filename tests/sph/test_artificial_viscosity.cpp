#include <gtest/gtest.h>

#include <cmath>

#include "sph/artificial_viscosity.hpp"

namespace tribosph::sph {
namespace {

/// Eq. (5) as the paper writes it: Π = (−A c̄ μ + B μ²) / ρ̄ for v_ij·r_ij < 0, else 0.
double paper_eq5(double A, double B, double eps, double vr, double r2, double h, double ci,
                 double cj, double rhoi, double rhoj) {
    if (vr >= 0) return 0.0;
    const double mu = h * vr / (r2 + eps * h * h);
    return (-A * 0.5 * (ci + cj) * mu + B * mu * mu) / (0.5 * (rhoi + rhoj));
}

TEST(ArtificialViscosity, IsEquationFiveForApproachingPairsAndZeroForReceding) {
    const ArtificialViscosity av{1.0, 2.0, 0.01};
    const double h = 1.03e-6, c = 2984.0, rho = 7874.0;
    int approaching = 0;
    for (const double r : {0.3e-6, 0.855e-6, 2.1e-6, 3.5e-6})
        for (const double v : {-120.0, -3.0, -1e-4, 0.0, 2e-3, 45.0}) {
            const double vr = v * r, r2 = r * r;
            const double want = paper_eq5(1.0, 2.0, 0.01, vr, r2, h, c, 1.01 * c, rho, 0.99 * rho);
            const double got = av(vr, r2, h, c, 1.01 * c, rho, 0.99 * rho);
            if (vr < 0) {
                ++approaching;
                EXPECT_GT(got, 0.0) << "r " << r << " v " << v;
                EXPECT_NEAR(got, want, 1e-14 * std::abs(want)) << "r " << r << " v " << v;
            } else {
                EXPECT_EQ(got, 0.0) << "r " << r << " v " << v;
            }
            // symmetric in i and j
            EXPECT_EQ(got, av(vr, r2, h, 1.01 * c, c, 0.99 * rho, rho));
        }
    EXPECT_EQ(approaching, 12);
}

}  // namespace
}  // namespace tribosph::sph
