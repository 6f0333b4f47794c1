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

/// 2^(j/16), j = 0 … 15, each the float nearest to it.
inline constexpr float two_to_sixteenths_float[16] = {
    0x1.000000p+0f, 0x1.0b5586p+0f, 0x1.172b84p+0f, 0x1.2387a6p+0f, 0x1.306fe0p+0f, 0x1.3dea64p+0f,
    0x1.4bfdaep+0f, 0x1.5ab07ep+0f, 0x1.6a09e6p+0f, 0x1.7a1148p+0f, 0x1.8ace54p+0f, 0x1.9c4918p+0f,
    0x1.ae89fap+0f, 0x1.c199bep+0f, 0x1.d5818ep+0f, 0x1.ea4afap+0f};

/// exp(x) for −80 ≤ x ≤ 0 in single precision, lane by lane (FloatLanes or WideFloatLanes):
/// the scheme of the double one below (x = (16 k + j) ln2/16 + r, |r| ≤ ln2/32) with e^r to
/// degree 4 (truncation < 5e-11), 2^(j/16) from a table of 16 floats and 2^k in the float
/// exponent bits. Relative error below 3e-7 (tested against std::exp).
template <class T>
[[gnu::always_inline]] inline T exp_float(T x) {
    using Bits = std::conditional_t<is_wide_float_lanes<T>, WideFloatLaneBits, FloatLaneBits>;
    constexpr float sixteen_over_ln2 = 23.0831206542f;
    constexpr float ln2_16_hi = 0x1.62ep-5f;  // ln2/16 to 13 bits: md · hi is exact for |md| < 2^11
    constexpr float ln2_16_lo = 0x1.0bfbe8p-19f;  // ln2/16 − hi
    constexpr float shifter = 12582912.0f;        // 1.5 · 2^23: rounds to an integer
    const T shifted = x * sixteen_over_ln2 + shifter;
    const T md = shifted - shifter;
    const T r = (x - md * ln2_16_hi) - md * ln2_16_lo;
    const T r2 = r * r;
    const T q = (0.5f + r * (1.0f / 6.0f)) + r2 * (1.0f / 24.0f);
    const T p = 1.0f + (r + r2 * q);
    const auto bits = std::bit_cast<Bits>(shifted);
    constexpr const float* t = two_to_sixteenths_float;
    T table;
    if constexpr (is_wide_float_lanes<T>) {  // one permute of 16
        const T all = {t[0], t[1], t[2],  t[3],  t[4],  t[5],  t[6],  t[7],
                       t[8], t[9], t[10], t[11], t[12], t[13], t[14], t[15]};
        table = __builtin_shuffle(all, bits & 15u);
    } else {  // a two-table permute
        const T low = {t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7]};
        const T high = {t[8], t[9], t[10], t[11], t[12], t[13], t[14], t[15]};
        table = __builtin_shuffle(low, high, bits & 15u);
    }
    // the low 23 bits of `shifted` hold 2^22 + m: shifted right by 4, its low 9 bits plus 127
    // are the biased exponent of 2^k (k ≥ −116 for x ≥ −80)
    const T two_k = std::bit_cast<T>(((bits >> 4) + 127u) << 23);
    return (p * table) * two_k;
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
[[gnu::always_inline]] inline T fast_exp_double(T x) {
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

/// exp(x) for x ≤ 0 as the pair loop needs it: fast_exp_double for double and Lanes (the same
/// bits), exp_detail::exp_float with x clamped at −80 for FloatLanes.
template <class T>
[[gnu::always_inline]] inline T fast_exp_unclamped(T x) {
    if constexpr (is_float_lanes<T>) {  // single precision: clamped at −80 (no cost to speak of)
        return exp_detail::exp_float(where(x < -80.0f, splat<T>(-80.0), x));
    } else {
        return fast_exp_double(x);
    }
}

/// exp(x) for x ≤ 0: fast_exp_unclamped with x < −700 clamped to −700 (so always finite and
/// positive). T = double or Lanes (lane by lane).
template <class T>
[[gnu::always_inline]] inline T fast_exp_nonpositive(T x) {
    return fast_exp_unclamped(where(x < -700.0, splat<T>(-700.0), x));
}

}  // namespace tribosph::sph
