#pragma once

#include <bit>

#include "sph/lanes.hpp"

namespace tribosph::sph {

/// exp(x) for x ≤ 0 written so that the compiler can vectorise it inside a SIMD loop (no
/// library call, no branch): x = k ln2 + r with |r| ≤ ln2/2 (Cody–Waite split of ln2), e^r by
/// its Taylor polynomial to degree 13 (truncation < 1e-17), 2^k assembled in the exponent bits.
/// Relative error below 4e-16 for −700 ≤ x ≤ 0 (tested against std::exp); x < −700 is clamped.
/// T = double or Lanes (lane by lane).
template <class T>
[[gnu::always_inline]] inline T fast_exp_nonpositive(T x) {
    constexpr double log2e = 1.4426950408889634;
    constexpr double ln2_hi = 6.93147180369123816490e-01;
    constexpr double ln2_lo = 1.90821492927058770002e-10;
    constexpr double shifter = 6755399441055744.0;  // 1.5 · 2^52: rounds to an integer
    x = where(x < -700.0, splat<T>(-700.0), x);
    const T shifted = x * log2e + shifter;  // low mantissa bits hold k = round(x / ln2)
    const T kd = shifted - shifter;
    const T r = (x - kd * ln2_hi) - kd * ln2_lo;
    // Σ_{k ≤ 13} r^k / k! = 1 + r + r² Q(r), Q by Estrin's scheme in r² and r⁴: a dependency
    // chain of 7 operations instead of Horner's 13 (consecutive pairs of the pair loop overlap),
    // with the large terms 1 + r added last, as in Horner's order, for the rounding.
    const T r2 = r * r, r4 = r2 * r2;
    const T q01 = 1.0 / 2.0 + r * (1.0 / 6.0);
    const T q23 = 1.0 / 24.0 + r * (1.0 / 120.0);
    const T q45 = 1.0 / 720.0 + r * (1.0 / 5040.0);
    const T q67 = 1.0 / 40320.0 + r * (1.0 / 362880.0);
    const T q89 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0);
    const T q1011 = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
    const T q0_3 = q01 + r2 * q23, q4_7 = q45 + r2 * q67, q8_11 = q89 + r2 * q1011;
    const T q = q0_3 + r4 * (q4_7 + r4 * q8_11);
    const T p = 1.0 + (r + r2 * q);
    // (bits + 1023) << 52 keeps the low 12 bits: the biased exponent k + 1023 of 2^k
    const T two_k = std::bit_cast<T>((std::bit_cast<bits_of<T>>(shifted) + 1023) << 52);
    return p * two_k;
}

}  // namespace tribosph::sph
