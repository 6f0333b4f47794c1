#pragma once

#include <cstdint>

#include "sph/lanes.hpp"

namespace tribosph::sph {

/// The two precisions of the pair loop (run.precision), each a lane type V of 8 members and
/// the element type E of the fields it reads:
/// - DoublePairs: the fields as the state holds them, in double;
/// - MixedPairs: single-precision copies (sph::MixedFields), positions, velocities and a^n as
///   float offsets from their cluster's origin (its first member, in double), so that a pair's
///   separation is its clusters' difference, in double and rounded once, plus the difference of
///   two offsets of the size of a cluster — resolved to float's 6e-8 of the cluster, not of the
///   track, wherever the bodies are and however fast they slide.
/// Either way each particle's sums are kept in double (widen).
struct DoublePairs {
    using V = Lanes;
    using E = double;
    static constexpr bool relative = false;
};
struct MixedPairs {
    using V = FloatLanes;
    using E = float;
    static constexpr bool relative = true;
};
/// MixedPairs with two listed full clusters per vector (TwoClusters): the pair entries of
/// the mixed loop, 16 lanes.
struct MixedWidePairs {
    using V = WideFloatLanes;
    using E = float;
    static constexpr bool relative = true;
};

/// The origin of one cluster in the mixed pair loop: its first member's x, y, z, v and a^n.
struct ClusterOrigin {
    static constexpr int position = 0, velocity = 3, acceleration = 6;
    double of[9];
};

/// Raw views of the fields the pair loop reads, in its precision's element type E. In mixed
/// precision x … az are offsets from `origin[cluster]` (null in double).
template <class E>
struct PairInputs {
    const E *x, *y, *z, *vx, *vy, *vz, *rho, *mass;
    const E *h, *c, *vol, *txx, *tyy, *tzz, *txy, *txz, *tyz;
    const E *ax, *ay, *az;  ///< the rates' a before the pass (the step's a^n)
    const ClusterOrigin* origin;
};

/// The mask of a comparison of V's lanes.
template <class V>
using MaskOf = decltype(V{} < V{});

/// Which lanes of a packed entry take its first cluster (a mask of `PackedPair::first_lanes`).
template <class V>
[[gnu::always_inline]] inline MaskOf<V> first_lanes_mask(std::uint32_t first_lanes) {
    using Bits = std::conditional_t<is_lanes<V>, LaneBits, FloatLaneBits>;
    const Bits bit = {1, 2, 4, 8, 16, 32, 64, 128};
    return ((Bits{} + first_lanes) & bit) != 0;
}

/// Eight elements at any address aligned to an element (the fields of a listed cluster).
using UnalignedLanes = double __attribute__((vector_size(lane_count * sizeof(double)), aligned(8)));
using UnalignedFloatLanes =
    float __attribute__((vector_size(lane_count * sizeof(float)), aligned(4)));

/// The 8 elements from `p` as one V.
template <class V>
[[gnu::always_inline]] inline V load_lanes(const element_of<V>* p) {
    if constexpr (is_lanes<V>)
        return *reinterpret_cast<const UnalignedLanes*>(p);
    else
        return *reinterpret_cast<const UnalignedFloatLanes*>(p);
}

/// A listed cluster of 8 (`index` in the list, `first` its first member): each field read as
/// one vector; `per_cluster(f)` the value f(index) of the cluster in every lane.
template <class V>
struct FullCluster {
    std::uint32_t first, index;
    template <class E>
    [[gnu::always_inline]] V operator()(const E* field) const {
        return load_lanes<V>(field + first);
    }
    template <class F>
    [[gnu::always_inline]] V per_cluster(const F& f) const {
        return splat<V>(f(index));
    }
};

/// A listed cluster of fewer than 8: the lanes beyond it repeat its first member (finite
/// values, masked out).
template <class V>
struct PartialCluster {
    std::uint32_t first, count, index;
    template <class E>
    [[gnu::always_inline]] V operator()(const E* field) const {
        V v;
        for (std::uint32_t l = 0; l < lane_count; ++l) v[l] = field[first + (l < count ? l : 0)];
        return v;
    }
    template <class F>
    [[gnu::always_inline]] V per_cluster(const F& f) const {
        return splat<V>(f(index));
    }
};

/// Two listed full clusters in one vector (neighbors::PackedPair): lane l from the first
/// where `from_first`, else from the second.
template <class V>
struct PackedClusters {
    std::uint32_t first, second, first_index, second_index;
    MaskOf<V> from_first;
    template <class E>
    [[gnu::always_inline]] V operator()(const E* field) const {
        return where(from_first, load_lanes<V>(field + first), load_lanes<V>(field + second));
    }
    template <class F>
    [[gnu::always_inline]] V per_cluster(const F& f) const {
        return where(from_first, splat<V>(f(first_index)), splat<V>(f(second_index)));
    }
};

/// Two listed full clusters in one WideFloatLanes: lanes 0–7 the members of the first, 8–15
/// those of the second.
struct TwoClusters {
    std::uint32_t first, second, first_index, second_index;
    [[gnu::always_inline]] WideFloatLanes operator()(const float* field) const {
        const FloatLanes a = load_lanes<FloatLanes>(field + first);
        const FloatLanes b = load_lanes<FloatLanes>(field + second);
        return __builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    }
    template <class F>
    [[gnu::always_inline]] WideFloatLanes per_cluster(const F& f) const {
        const FloatLanes a = splat<FloatLanes>(f(first_index));
        const FloatLanes b = splat<FloatLanes>(f(second_index));
        return __builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    }
};

/// The 8 lanes at `p`, 64-byte aligned (a block of the workspace).
[[gnu::always_inline]] inline Lanes& block(double* p) {
    return *reinterpret_cast<Lanes*>(p);
}

/// Where the j side of a pair's terms goes: nowhere (i's side only), the sums of one listed
/// cluster, or those of the two of a packed entry, each lane to its own cluster's. The sums
/// are double; a term in V is widened to them.
struct NoJSums {
    static constexpr bool adds = false;
    template <class V>
    void add(std::size_t, V) const {}
    template <class V>
    void subtract(std::size_t, V) const {}
};
struct ClusterJSums {
    static constexpr bool adds = true;
    double* to;  ///< the listed cluster's sums (SumLayout::at(sums, cluster, 0))
    template <class V>
    [[gnu::always_inline]] void add(std::size_t field, V v) const {
        block(to + field * lane_count) += widen(v);
    }
    template <class V>
    [[gnu::always_inline]] void subtract(std::size_t field, V v) const {
        block(to + field * lane_count) -= widen(v);
    }
};
/// The j sides of TwoClusters: each half widened to its own cluster's sums.
struct TwoClusterJSums {
    static constexpr bool adds = true;
    double *first, *second;
    [[gnu::always_inline]] void add(std::size_t field, WideFloatLanes v) const {
        block(first + field * lane_count) += low_half_in_double(v);
        block(second + field * lane_count) += high_half_in_double(v);
    }
    [[gnu::always_inline]] void subtract(std::size_t field, WideFloatLanes v) const {
        block(first + field * lane_count) -= low_half_in_double(v);
        block(second + field * lane_count) -= high_half_in_double(v);
    }
};
struct PackedJSums {
    static constexpr bool adds = true;
    double *first, *second;
    MaskOf<Lanes> from_first, from_second;  ///< the second: the complement (each one masked update)
    template <class V>
    [[gnu::always_inline]] void add(std::size_t field, V v) const {
        const Lanes w = widen(v);
        Lanes& a = block(first + field * lane_count);
        Lanes& b = block(second + field * lane_count);
        a = where(from_first, a + w, a);
        b = where(from_second, b + w, b);
    }
    template <class V>
    [[gnu::always_inline]] void subtract(std::size_t field, V v) const {
        const Lanes w = widen(v);
        Lanes& a = block(first + field * lane_count);
        Lanes& b = block(second + field * lane_count);
        a = where(from_first, a - w, a);
        b = where(from_second, b - w, b);
    }
};

}  // namespace tribosph::sph
