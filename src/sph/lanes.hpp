#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace tribosph::sph {

/// Eight doubles computed together: the particles of one cluster in the pair loop (GCC/Clang
/// vector extension; one AVX-512 register, two AVX2 or four SSE2 registers). Arithmetic is
/// element-wise with the scalar IEEE rounding, so each lane gives what the scalar code gives.
/// The functions below are templates over T = double or Lanes, and always inlined (a Lanes
/// argument passed out of line would depend on the instruction set: GCC's -Wpsabi, off for
/// tribosph_core).
inline constexpr std::size_t lane_count = 8;
using Lanes = double __attribute__((vector_size(lane_count * sizeof(double))));
using LaneBits = std::uint64_t __attribute__((vector_size(lane_count * sizeof(double))));

/// Eight floats, the same lanes in single precision (run.precision = "mixed": one AVX2
/// register, half the bytes of Lanes), and its bits.
using FloatLanes = float __attribute__((vector_size(lane_count * sizeof(float))));
using FloatLaneBits = std::uint32_t __attribute__((vector_size(lane_count * sizeof(float))));
/// Sixteen floats (one AVX-512 register): two listed clusters of 8 against one particle.
using WideFloatLanes = float __attribute__((vector_size(2 * lane_count * sizeof(float))));
using WideFloatLaneBits =
    std::uint32_t __attribute__((vector_size(2 * lane_count * sizeof(float))));

template <class T>
inline constexpr bool is_lanes = std::is_same_v<T, Lanes>;
template <class T>
inline constexpr bool is_wide_float_lanes = std::is_same_v<T, WideFloatLanes>;
template <class T>
inline constexpr bool is_float_lanes = std::is_same_v<T, FloatLanes> || is_wide_float_lanes<T>;

/// The element type of T (double for double and Lanes, float for float and FloatLanes).
template <class T>
using element_of = std::conditional_t<is_float_lanes<T> || std::is_same_v<T, float>, float, double>;

/// The unsigned 64-bit integer type with the layout of T.
template <class T>
using bits_of = std::conditional_t<is_lanes<T>, LaneBits, std::uint64_t>;

/// x in every lane of T (a double stays a double; rounded to float for FloatLanes).
template <class T>
[[gnu::always_inline]] inline T splat(double x) {
    if constexpr (is_lanes<T>)
        return Lanes{} + x;
    else if constexpr (is_float_lanes<T>)
        return T{} + static_cast<float>(x);
    else
        return static_cast<T>(x);
}

/// Lanes 0–7 and 8–15 of a WideFloatLanes, and 8 float lanes, in double. Written lane by lane,
/// which GCC 12 turns into one vcvtps2pd per 8 (its __builtin_convertvector takes four
/// instructions for what AVX-512 does in one).
[[gnu::always_inline]] inline Lanes low_half_in_double(WideFloatLanes v) {
    return Lanes{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
}
[[gnu::always_inline]] inline Lanes high_half_in_double(WideFloatLanes v) {
    return Lanes{v[8], v[9], v[10], v[11], v[12], v[13], v[14], v[15]};
}
[[gnu::always_inline]] inline Lanes in_double(FloatLanes v) {
    return Lanes{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
}

/// The lanes of v in double (the identity for Lanes; for WideFloatLanes its two halves added
/// in double, lane l + lane l + 8): sums are kept in double in either precision.
template <class V>
[[gnu::always_inline]] inline Lanes widen(V v) {
    if constexpr (is_lanes<V>)
        return v;
    else if constexpr (is_wide_float_lanes<V>)
        return low_half_in_double(v) + high_half_in_double(v);
    else
        return in_double(v);
}

/// 0, 1, … in the lanes of V.
template <class V>
[[gnu::always_inline]] inline V lane_index() {
    if constexpr (is_wide_float_lanes<V>)
        return V{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
    else
        return V{0, 1, 2, 3, 4, 5, 6, 7};
}

/// a where `condition` holds, else b (lane by lane for Lanes).
template <class C, class T>
[[gnu::always_inline]] inline T where(C condition, T a, T b) {
    return condition ? a : b;
}

/// x rounded to the nearest integer, ties to even (std::nearbyint in the default rounding
/// mode) for |x| < 2^51: adding and subtracting 1.5 · 2^52 drops the fraction bits.
template <class T>
[[gnu::always_inline]] inline T nearest_integer(T x) {
    constexpr double shifter = 6755399441055744.0;
    return (x + shifter) - shifter;
}

}  // namespace tribosph::sph
