#pragma once

#include <bit>
#include <cstdint>

#include "sph/lanes.hpp"

namespace tribosph::sph {

/// cbrt(x) for normal x > 0 written so that the compiler can vectorise it (no library call, no
/// branch): x = 2^{3k + r} m with m in [1, 2) and r in {0, 1, 2} from the bits, s = 2^r m in
/// [1, 8), s^{1/3} from a cubic first guess (relative error 1.4e-2), two Halley steps and one
/// Newton step, times 2^k. Within 1 ulp of the cube root (tested against long double). T = double
/// or Lanes.
template <class T>
[[gnu::always_inline]] inline T fast_cbrt_positive(T x) {
    using B = bits_of<T>;
    constexpr std::uint64_t mantissa = (std::uint64_t{1} << 52) - 1;
    constexpr std::uint64_t exponent_of_one = std::uint64_t{1023} << 52;
    constexpr double two52 = 4503599627370496.0;    // 2^52: its low mantissa bits hold an integer
    constexpr double shifter = 6755399441055744.0;  // 1.5 · 2^52: rounds to an integer
    const B bits = std::bit_cast<B>(x);
    const T e = std::bit_cast<T>((bits >> 52) | std::bit_cast<std::uint64_t>(two52)) -
                (two52 + 1023.0);                               // the unbiased exponent
    const T k = ((e - 1.0) * (1.0 / 3.0) + shifter) - shifter;  // e = 3k + r
    const T r = e - 3.0 * k;
    const T s = std::bit_cast<T>((bits & mantissa) | exponent_of_one) *
                (1.0 + r + 0.5 * r * (r - 1.0));  // 2^r m
    T y = 0.7091206995822306 +
          s * (0.3400291293011441 + s * (-0.03749812135376113 + s * 0.0019168345431394007));
    for (int step = 0; step < 2; ++step) {  // Halley: cubic convergence
        const T y3 = y * y * y;
        y = y * (y3 + 2.0 * s) / (2.0 * y3 + s);
    }
    y -= (y - s / (y * y)) * (1.0 / 3.0);  // Newton
    const T two_k = std::bit_cast<T>((std::bit_cast<B>(k + shifter) + 1023) << 52);
    return y * two_k;
}

}  // namespace tribosph::sph
