#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace tribosph::io {

/// The checksum of a per-particle dataset of a checkpoint (format 3): the sum, modulo 2^64, over
/// its rows of mix(bits(value) + (row + 1) · φ), φ = 2^64 / golden ratio and mix the SplitMix64
/// finaliser. For a given row the term is a bijection of the value's bits (both steps are), so
/// damage to any one row always changes the sum; the sum does not depend on which rank adds
/// which rows, or in what order, so every rank adds its own rows and one reduction gives the
/// dataset's checksum (and one rank streaming the file gives the same).
class RowChecksum {
  public:
    /// Adds the value of row `row` (a double, or an integer of up to 64 bits).
    template <class T>
    void add(std::uint64_t row, T value) {
        sum_ += mix(bits(value) + (row + 1) * 0x9e3779b97f4a7c15ull);
    }
    std::uint64_t value() const { return sum_; }

  private:
    template <class T>
    static std::uint64_t bits(T value) {
        if constexpr (std::is_floating_point_v<T>) {
            static_assert(sizeof(T) == sizeof(std::uint64_t));
            std::uint64_t b;
            std::memcpy(&b, &value, sizeof b);
            return b;
        } else {
            return static_cast<std::uint64_t>(static_cast<std::make_unsigned_t<T>>(value));
        }
    }
    static std::uint64_t mix(std::uint64_t z) {
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }

    std::uint64_t sum_ = 0;
};

}  // namespace tribosph::io
