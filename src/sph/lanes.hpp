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

template <class T>
inline constexpr bool is_lanes = std::is_same_v<T, Lanes>;

/// The unsigned 64-bit integer type with the layout of T.
template <class T>
using bits_of = std::conditional_t<is_lanes<T>, LaneBits, std::uint64_t>;

/// x in every lane of T (a double stays a double).
template <class T>
[[gnu::always_inline]] inline T splat(double x) {
    if constexpr (is_lanes<T>)
        return Lanes{} + x;
    else
        return x;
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
