#pragma once

#include <bit>
#include <cstdint>

#include "sph/lanes.hpp"

namespace tribosph::sph {

namespace exp_detail {

/// 2^(j/16), j = 0 … 15, each the double nearest to it.
inline constexpr double two_to_sixteenths[16] = {
    0x1.0000000000000p+0, 0x1.0b5586cf9890fp+0, 0x1.172b83c7d517bp+0, 0x1.2387a6e756238p+0,
    0x1.306fe0a31b715p+0, 0x1.3dea64c123422p+0, 0x1.4bfdad5362a27p+0, 0x1.5ab07dd485429p+0,
    0x1.6a09e667f3bcdp+0, 0x1.7a11473eb0187p+0, 0x1.8ace5422aa0dbp+0, 0x1.9c49182a3f090p+0,
    0x1.ae89f995ad3adp+0, 0x1.c199bdd85529cp+0, 0x1.d5818dcfba487p+0, 0x1.ea4afa2a490dap+0};

/// 2^(j/16) for the low 4 bits j of `bits` (lane by lane for Lanes: one two-table permute).
template <class T>
[[gnu::always_inline]] inline T sixteenth_power(bits_of<T> bits) {
    if constexpr (is_lanes<T>) {
        constexpr const double* t = two_to_sixteenths;
        const Lanes low = {t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7]};
        const Lanes high = {t[8], t[9], t[10], t[11], t[12], t[13], t[14], t[15]};
        return __builtin_shuffle(low, high, bits & 15);
    } else {
        return two_to_sixteenths[bits & 15];
    }
}

}  // namespace exp_detail

/// exp(x) for −708 ≤ x ≤ 0, written so that the compiler can vectorise it inside a SIMD loop (no
/// library call, no branch): x = (16 k + j) ln2/16 + r with |r| ≤ ln2/32 (Cody–Waite split of
/// ln2/16), e^r by its Taylor polynomial to degree 7 (truncation < 2e-18), 2^(j/16) from a
/// table of 16 and 2^k assembled in the exponent bits. Relative error below 4e-16 (tested
/// against std::exp). Below −708 the result is a meaningless value (possibly not finite): for
/// callers that discard it there, as the pair loop does beyond the cutoff (where −q² < −κ²).
/// T = double or Lanes (lane by lane).
template <class T>
[[gnu::always_inline]] inline T fast_exp_unclamped(T x) {
    constexpr double sixteen_over_ln2 = 23.083120654223414;
    constexpr double ln2_16_hi = 0x1.62e42fee00000p-5;  // ln2/16 to 32 bits: kd · hi is exact
    constexpr double ln2_16_lo = 1.1926343307941173e-11;
    constexpr double shifter = 6755399441055744.0;     // 1.5 · 2^52: rounds to an integer
    const T shifted = x * sixteen_over_ln2 + shifter;  // low mantissa bits: m = round(16 x/ln2)
    const T md = shifted - shifter;
    const T r = (x - md * ln2_16_hi) - md * ln2_16_lo;
    // Σ_{k ≤ 7} r^k / k! = 1 + r + r² Q(r), Q by Estrin's scheme in r² (a chain of 4 operations
    // instead of Horner's 7), with the large terms 1 + r added last, as in Horner's order.
    const T r2 = r * r;
    const T q01 = 1.0 / 2.0 + r * (1.0 / 6.0);
    const T q23 = 1.0 / 24.0 + r * (1.0 / 120.0);
    const T q45 = 1.0 / 720.0 + r * (1.0 / 5040.0);
    const T q = q01 + r2 * (q23 + r2 * q45);
    const T p = 1.0 + (r + r2 * q);
    // m = 16 k + j: the low mantissa bits of `shifted` hold 2^51 + m, so its low 4 bits are j
    // and, shifted right by 4, its low 12 bits plus 1023 the biased exponent of 2^k
    const auto bits = std::bit_cast<bits_of<T>>(shifted);
    const T two_k = std::bit_cast<T>(((bits >> 4) + 1023) << 52);
    return (p * exp_detail::sixteenth_power<T>(bits)) * two_k;
}

/// exp(x) for x ≤ 0: fast_exp_unclamped with x < −700 clamped to −700 (so always finite and
/// positive). T = double or Lanes (lane by lane).
template <class T>
[[gnu::always_inline]] inline T fast_exp_nonpositive(T x) {
    return fast_exp_unclamped(where(x < -700.0, splat<T>(-700.0), x));
}

}  // namespace tribosph::sph
