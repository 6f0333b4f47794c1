#pragma once

#include <cmath>
#include <numbers>

#include "sph/fast_exp.hpp"

namespace tribosph::sph {

/// Super-Gaussian kernel, paper eq. (4) with q = r/h (SPEC §3):
///   W(r, h) = (5/2 − q²) exp(−q²) / (π^{3/2} h³),
/// whose integral over all space is exactly 1. Truncated by the caller at r = κ h. The
/// exponential is `fast_exp_nonpositive` (within 4e-16 of std::exp, and vectorisable).
struct SuperGaussianKernel {
    static constexpr double norm =  // π^{-3/2}
        std::numbers::inv_sqrtpi * std::numbers::inv_sqrtpi * std::numbers::inv_sqrtpi;

    static double value(double r, double h) {
        const double q2 = (r * r) / (h * h);
        return norm * (2.5 - q2) * fast_exp_nonpositive(-q2) / (h * h * h);
    }

    /// dW/dr = −q (7 − 2q²) exp(−q²) / (π^{3/2} h⁴); ∇_i W_ij = (dW/dr) r_ij / r.
    static double derivative(double r, double h) {
        const double inv_h = 1.0 / h;
        const double q = r * inv_h;
        const double q2 = q * q;
        return -norm * q * (7.0 - 2.0 * q2) * fast_exp_nonpositive(-q2) * inv_h * inv_h * inv_h *
               inv_h;
    }

    /// dW/dr / r, the factor that multiplies r_ij in ∇_i W_ij (finite at r → 0), at q² = r²/h²
    /// ≤ 708 and 1/h (beyond, a meaningless value: the pair loop discards it beyond the cutoff,
    /// q² ≥ κ²); T = double or Lanes, or FloatLanes (in single precision, with its exp). The
    /// factor of the exponential is formed beside it, so that in the pair loop one product, not
    /// four, waits for the exp.
    template <class T>
    [[gnu::always_inline]] static T derivative_over_r_at(T q2, T inv_h) {
        using E = element_of<T>;
        constexpr E two_norm = static_cast<E>(2.0 * norm), seven_norm = static_cast<E>(7.0 * norm);
        const T inv_h2 = inv_h * inv_h;
        const T factor = (two_norm * q2 - seven_norm) * (inv_h2 * inv_h2 * inv_h);
        return factor * fast_exp_unclamped(-q2);
    }

    /// The same at r² and h.
    template <class T>
    [[gnu::always_inline]] static T derivative_over_r(T r2, T h) {
        const T inv_h = 1.0 / h;
        return derivative_over_r_at(r2 * (inv_h * inv_h), inv_h);
    }
};

}  // namespace tribosph::sph
