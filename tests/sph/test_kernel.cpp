// Tests of the super-Gaussian kernel, paper eq. (4) with q = r/h (SPEC §3):
//   W(r, h) = (5/2 − q²) exp(−q²) / (π^{3/2} h³), truncated at r = κ h.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "sph/kernel.hpp"

using tribosph::sph::SuperGaussianKernel;

/// Composite 5-point Gauss–Legendre quadrature of f over [a, b] with `panels` panels
/// (exact for polynomials of degree 9 per panel; ~1e-15 relative for these smooth integrands).
static double gauss_legendre(const std::function<double(double)>& f, double a, double b,
                             int panels = 400) {
    static constexpr std::array<double, 5> x{0.0, -0.5384693101056831, 0.5384693101056831,
                                             -0.9061798459386640, 0.9061798459386640};
    static constexpr std::array<double, 5> w{0.5688888888888889, 0.4786286704993665,
                                             0.4786286704993665, 0.2369268850561891,
                                             0.2369268850561891};
    const double step = (b - a) / panels;
    double sum = 0;
    for (int p = 0; p < panels; ++p) {
        const double mid = a + (p + 0.5) * step;
        for (int k = 0; k < 5; ++k) sum += w[k] * f(mid + 0.5 * step * x[k]);
    }
    return 0.5 * step * sum;
}

/// ∫_{|r|<κh} W d³r in closed form: 4/√π ∫_0^κ q²(5/2 − q²) e^{−q²} dq
/// = erf(κ) + (2/√π) κ (κ² − 1) e^{−κ²}  (integration by parts, independent of any quadrature).
static double truncated_integral_closed_form(double kappa) {
    return std::erf(kappa) + 2.0 * std::numbers::inv_sqrtpi * kappa * (kappa * kappa - 1.0) *
                                 std::exp(-kappa * kappa);
}

/// The same integral by quadrature of the dimensionless integrand.
static double truncated_integral_quadrature(double kappa) {
    const double pi32 = std::pow(std::numbers::pi, 1.5);
    return gauss_legendre(
        [&](double q) {
            return 4.0 * std::numbers::pi * q * q * (2.5 - q * q) * std::exp(-q * q) / pi32;
        },
        0.0, kappa);
}

TEST(SuperGaussianKernel, SphereIntegralEqualsAnalyticTruncatedValue) {
    for (const double h : {1.0, 1.0326e-6}) {
        for (const double kappa : {1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0}) {
            // 3D integral of the code's W over the sphere r < κh: 4π ∫ r² W(r, h) dr.
            const double integral_3d = gauss_legendre(
                [&](double r) {
                    return 4.0 * std::numbers::pi * r * r * SuperGaussianKernel::value(r, h);
                },
                0.0, kappa * h);
            const double quad = truncated_integral_quadrature(kappa);
            const double closed = truncated_integral_closed_form(kappa);
            EXPECT_NEAR(quad, closed, 1e-13) << "kappa " << kappa;
            EXPECT_NEAR(integral_3d, closed, 1e-12) << "kappa " << kappa << " h " << h;
        }
    }
    // → 1 as κ grows; the deviation shrinks monotonically beyond κ = 2.
    double previous = 1.0;
    for (const double kappa : {2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0}) {
        const double dev = std::abs(truncated_integral_quadrature(kappa) - 1.0);
        EXPECT_LT(dev, previous) << "kappa " << kappa;
        previous = dev;
    }
    EXPECT_LT(std::abs(truncated_integral_quadrature(6.0) - 1.0), 1e-12);
    EXPECT_LT(std::abs(truncated_integral_quadrature(4.0) - 1.0), 1e-5);
    // At the default κ = 3 the truncated kernel integrates to 1 + 3.320e-3 (the cut removes the
    // negative tail q > sqrt(5/2)). NOTE: this is 3.3e-3 from 1, not < 1e-3; κ ≥ 3.4 is needed
    // for 1e-3 (κ = 3.5 gives 2.1e-4).
    const double i3 = truncated_integral_quadrature(3.0);
    std::printf("[ kernel ] truncated integral at kappa = 3: 1 + %.6e\n", i3 - 1.0);
    EXPECT_NEAR(i3 - 1.0, 3.31998e-3, 1e-7);
    EXPECT_LT(std::abs(i3 - 1.0), 5e-3);
    EXPECT_LT(std::abs(truncated_integral_quadrature(3.5) - 1.0), 1e-3);
}

TEST(SuperGaussianKernel, FullSpaceIntegralIsOneOnA3DGrid) {
    // Midpoint sum on a Cartesian grid of spacing h/4 over the cube |x_k| < 7h: for this smooth
    // rapidly decaying function the error is far below round-off. Checks the π^{-3/2} h^{-3}
    // normalisation independently of the radial reduction.
    const double h = 0.855e-6;
    const double d = h / 4.0;
    const int n = 28;  // cells per half-axis
    double sum = 0;
    for (int i = -n; i < n; ++i)
        for (int j = -n; j < n; ++j)
            for (int k = -n; k < n; ++k) {
                const double x = (i + 0.5) * d, y = (j + 0.5) * d, z = (k + 0.5) * d;
                sum += SuperGaussianKernel::value(std::sqrt(x * x + y * y + z * z), h);
            }
    EXPECT_NEAR(sum * d * d * d, 1.0, 1e-10);
}

TEST(SuperGaussianKernel, DerivativesMatchCentralFiniteDifferences) {
    for (const double h : {1.0, 1.0326e-6}) {
        const double max_dwdr = std::abs(SuperGaussianKernel::derivative(0.6 * h, h));  // ~ peak
        const double delta = 1e-5 * h;
        int checked = 0;
        for (int k = 1; k <= 400; ++k) {
            const double r = 3.6 * h * k / 400.0;
            const double fd = (SuperGaussianKernel::value(r + delta, h) -
                               SuperGaussianKernel::value(r - delta, h)) /
                              (2.0 * delta);
            const double dwdr = SuperGaussianKernel::derivative(r, h);
            // truncation error δ² W'''/6 ~ 1e-10 max|W'|, round-off ~ 1e-16 W/δ ~ 1e-11 max|W'|
            EXPECT_NEAR(dwdr, fd, 1e-8 * max_dwdr) << "r/h = " << r / h;
            const double over_r = SuperGaussianKernel::derivative_over_r(r * r, h);
            EXPECT_NEAR(over_r * r, dwdr, 1e-13 * max_dwdr) << "r/h = " << r / h;
            EXPECT_NEAR(over_r, fd / r, 1e-8 * max_dwdr / r) << "r/h = " << r / h;
            ++checked;
        }
        EXPECT_EQ(checked, 400);
        // r → 0: (dW/dr)/r → −7 / (π^{3/2} h⁵), finite; dW/dr(0) = 0.
        const double pi32 = std::pow(std::numbers::pi, 1.5);
        EXPECT_NEAR(SuperGaussianKernel::derivative_over_r(0.0, h) * std::pow(h, 5), -7.0 / pi32,
                    1e-14);
        EXPECT_EQ(SuperGaussianKernel::derivative(0.0, h), 0.0);
        // Sign change of the gradient at q² = 7/2 and of W at q² = 5/2.
        EXPECT_LT(SuperGaussianKernel::derivative(1.8 * h, h), 0.0);
        EXPECT_GT(SuperGaussianKernel::derivative(1.9 * h, h), 0.0);
        EXPECT_GT(SuperGaussianKernel::value(1.58 * h, h), 0.0);
        EXPECT_LT(SuperGaussianKernel::value(1.59 * h, h), 0.0);
    }
}

/// Sums over an interior particle of a simple-cubic lattice of spacing a, h = 1.2 a, κ = 3,
/// with volume m/ρ = a³.
struct LatticeSums {
    double w = 0;                  ///< Σ_j a³ W_ij (self term included)
    std::array<double, 3> grad{};  ///< Σ_j a³ ∇_i W_ij
    double grad_abs = 0;           ///< Σ_j a³ |∇_i W_ij|
    double moment[3][3]{};         ///< Σ_j a³ r_ij^α ∇_i^β W_ij (continuum: −δ^αβ)
    int neighbours = 0;
};

static LatticeSums lattice_sums(double a, double h, double kappa) {
    LatticeSums s;
    const double vol = a * a * a;
    const int n = static_cast<int>(std::ceil(kappa * h / a)) + 1;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            for (int k = -n; k <= n; ++k) {
                // r_ij = x_i − x_j with particle i at the origin, j at (i, j, k) a
                const double r_ij[3] = {-i * a, -j * a, -k * a};
                const double r2 = r_ij[0] * r_ij[0] + r_ij[1] * r_ij[1] + r_ij[2] * r_ij[2];
                if (r2 >= kappa * kappa * h * h) continue;
                s.w += vol * SuperGaussianKernel::value(std::sqrt(r2), h);
                if (r2 == 0.0) continue;
                ++s.neighbours;
                const double f = SuperGaussianKernel::derivative_over_r(r2, h);
                for (int b = 0; b < 3; ++b) {
                    s.grad[b] += vol * f * r_ij[b];
                    s.grad_abs += vol * std::abs(f * r_ij[b]);
                    for (int c = 0; c < 3; ++c) s.moment[b][c] += vol * r_ij[b] * f * r_ij[c];
                }
            }
    return s;
}

TEST(SuperGaussianKernel, LatticeSumOfWIsOneAtAnInteriorParticle) {
    for (const double a : {1.0, 0.855e-6}) {
        const LatticeSums s = lattice_sums(a, 1.2 * a, 3.0);
        std::printf("[ kernel ] a = %g: sum a^3 W = %.6f over %d neighbours\n", a, s.w,
                    s.neighbours);
        EXPECT_NEAR(s.w, 1.0, 0.01);
        EXPECT_EQ(s.neighbours, 178);  // sc lattice sites with 0 < r < 3.6 a
    }
}

TEST(SuperGaussianKernel, LatticeSumOfGradientVanishesAtAnInteriorParticle) {
    for (const double a : {1.0, 0.855e-6}) {
        const LatticeSums s = lattice_sums(a, 1.2 * a, 3.0);
        for (int b = 0; b < 3; ++b)
            EXPECT_LT(std::abs(s.grad[b]), 1e-14 * s.grad_abs) << "axis " << b;
        // The first moment behind the velocity-gradient estimate of eqs. (1), (8), (9):
        // Σ a³ r^α ∇^β W = −c δ^αβ with c → 1 in the continuum. The κ = 3 cut (W(3h) < 0) and the
        // lattice give c = 1.0265 at h = 1.2 a (continuum with the cut: 1.0196), so SPH
        // gradients of linear fields come out 2.7 % too large at this h.
        std::printf("[ kernel ] a = %g: first moment diag = %.6f\n", a, s.moment[0][0]);
        for (int b = 0; b < 3; ++b)
            for (int c = 0; c < 3; ++c) {
                if (b == c)
                    EXPECT_NEAR(s.moment[b][c], s.moment[0][0], 1e-13);
                else
                    EXPECT_NEAR(s.moment[b][c], 0.0, 1e-13);
            }
        EXPECT_NEAR(s.moment[0][0], -1.0, 0.03);
    }
}
