#include "sph/sph_rates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "particles/parallel_threshold.hpp"
#include "sph/artificial_viscosity.hpp"
#include "sph/deviatoric_stress.hpp"
#include "sph/equation_of_state.hpp"
#include "sph/flush_denormals.hpp"
#include "sph/kernel.hpp"
#include "sph/lanes.hpp"
#include "sph/mixed_fields.hpp"
#include "sph/pair_precision.hpp"
#include "sph/simd_dispatch.hpp"

namespace tribosph::sph {
namespace {

/// Where a pass keeps its sums in the workspace: per cluster, `count` blocks of 8 lanes (one
/// per member), in this order: dρ (1); the velocity gradient G^αβ of (8)–(9), row-major (xx,
/// xy, xz, yx, yy, yz, zx, zy, zz); a (2); 2 du and 2 du_visc (3) (the ½ applied after the loop);
/// in the state pass of a run's first step, the energy bracket of the step's first half-kick
/// (2 du of σ/ρ²|ⁿ at the step's start geometry); in the accelerations pass, a's two parts,
/// the stresses' (in a's place) and the artificial viscosity's, and the next step's first
/// half-kick bracket.
template <RatePass Pass>
struct SumLayout {
    static constexpr bool state_rates = Pass != RatePass::accelerations;
    static constexpr bool stresses = Pass == RatePass::all || Pass == RatePass::accelerations;
    static constexpr bool start_bracket = Pass == RatePass::state_and_start_bracket;
    static constexpr bool viscous_acceleration = Pass == RatePass::accelerations;
    static constexpr bool next_bracket = Pass == RatePass::accelerations;
    static constexpr std::size_t drho = 0, g = 1, du_start2 = 10;
    static constexpr std::size_t ax = state_rates ? 10 : 0, ay = ax + 1, az = ax + 2;
    static constexpr std::size_t du2 = ax + 3, du_visc2 = ax + 4;
    static constexpr std::size_t ax_visc = ax + 5, ay_visc = ax + 6, az_visc = ax + 7;
    /// In the accelerations pass the energy sums are the bracket's work on v_ij, in du2's
    /// place, and on a_ij^n: Σ m F (T·r_ij)·v_ij and Σ m F (T·r_ij)·a_ij^n (du and the next
    /// step's bracket are formed from them and du_visc2 after the loop).
    static constexpr std::size_t work = du2, kick_work = ax + 8;
    static constexpr std::size_t count = (state_rates ? 10 : 0) + (start_bracket ? 1 : 0) +
                                         (stresses ? 5 : 0) + (viscous_acceleration ? 3 : 0) +
                                         (next_bracket ? 1 : 0);
    /// The 8 lanes of field k of cluster c.
    static double* at(double* sums, std::size_t c, std::size_t k) {
        return sums + (c * count + k) * lane_count;
    }
};

/// The constants of the pair terms.
struct PairConstants {
    double kappa2;                  ///< κ²
    double step_dt;                 ///< the step's length (accelerations pass): r^n = r − dt v_ij
    double lx, inv_lx, ly, inv_ly;  ///< periods in x, y and their inverses (0: not periodic)
    ArtificialViscosity viscosity;  ///< (5), its A and B times viscosity_sign
};

/// What the pair loop reads of particle i, the same in every lane (in mixed precision x …
/// az offsets from the origin of its cluster). What a pass does not read stays unset.
template <class E>
struct Particle {
    E x, y, z, vx, vy, vz, h, mass, vol, rho, c;
    E t[6];        ///< σ/ρ² (in the state pass of a first step: of the step's start)
    E ax, ay, az;  ///< a^n (accelerations pass)
    std::uint32_t cluster;
};

template <RatePass Pass, class E>
[[gnu::always_inline]] inline Particle<E> load_particle(const PairInputs<E>& in, std::size_t i,
                                                        std::uint32_t cluster) {
    Particle<E> p;
    p.cluster = cluster;
    p.x = in.x[i], p.y = in.y[i], p.z = in.z[i];
    p.vx = in.vx[i], p.vy = in.vy[i], p.vz = in.vz[i];
    p.h = in.h[i], p.mass = in.mass[i], p.vol = in.vol[i];
    p.t[0] = in.txx[i], p.t[1] = in.tyy[i], p.t[2] = in.tzz[i];
    p.t[3] = in.txy[i], p.t[4] = in.txz[i], p.t[5] = in.tyz[i];
    if constexpr (Pass == RatePass::state || Pass == RatePass::state_and_start_bracket) return p;
    p.rho = in.rho[i], p.c = in.c[i];
    if constexpr (Pass == RatePass::accelerations)
        p.ax = in.ax[i], p.ay = in.ay[i], p.az = in.az[i];
    return p;
}

/// Particle i's sums over its list, one partial sum per lane (added up after the list).
template <class Sum>
struct LaneSums {
    Sum drho, g[9], ax, ay, az, du2, du_visc2;
    Sum du_start2;                                   ///< state pass of a first step
    Sum ax_visc, ay_visc, az_visc, work, kick_work;  ///< accelerations pass (SumLayout::work)
};

/// The lanes in which particle i sums its side of its list: Lanes in double; in mixed
/// precision WideFloatLanes, each lane over at most a few tens of its pairs, widened to double
/// once per particle (its j sides, added over the whole pass, go to double at once).
template <class P>
using SumOf = std::conditional_t<P::relative, WideFloatLanes, Lanes>;

/// v in the lanes of Sum: itself, or 8 float lanes as the first 8 of 16.
template <class Sum, class V>
[[gnu::always_inline]] inline Sum as_sum(V v) {
    if constexpr (std::is_same_v<Sum, V>)
        return v;
    else
        return __builtin_shufflevector(v, V{}, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14,
                                       15);
}

/// s += v and s −= v.
template <class Sum, class V>
[[gnu::always_inline]] inline void accumulate(Sum& s, V v) {
    s += as_sum<Sum>(v);
}
template <class Sum, class V>
[[gnu::always_inline]] inline void deduct(Sum& s, V v) {
    s -= as_sum<Sum>(v);
}

/// T·r_ij for the symmetric bracket T = (xx, yy, zz, xy, xz, yz).
template <class V>
struct TimesR {
    V x, y, z;
};
template <class V>
[[gnu::always_inline]] inline TimesR<V> times_r(V txx, V tyy, V tzz, V txy, V txz, V tyz, V dx,
                                                V dy, V dz) {
    return {txx * dx + txy * dy + txz * dz, txy * dx + tyy * dy + tyz * dz,
            txz * dx + tyz * dy + tzz * dz};
}

/// A difference i − j of a vector field (r, v or a^n).
template <class V>
struct Difference {
    V x, y, z;
};

/// In mixed precision, component `a` (ClusterOrigin::of) of the difference of the origins of
/// i's cluster and j's, in double and rounded once to float; a position's along a periodic
/// axis taken to its minimum image (the members of a cluster lie within a cell of each other,
/// so the clusters' image is each pair's where the pair is within the cutoff).
template <bool Periodic, class E, class J>
[[gnu::always_inline]] inline auto origin_difference(const PairConstants& k,
                                                     const PairInputs<E>& in, const Particle<E>& I,
                                                     const J& j, int a) {
    const double* from = in.origin[I.cluster].of;
    return j.per_cluster([&](std::uint32_t c) __attribute__((always_inline)) {
        double d = from[a] - in.origin[c].of[a];
        if constexpr (Periodic) {
            if (a == 0) d -= k.lx * nearest_integer(d * k.inv_lx);
            if (a == 1) d -= k.ly * nearest_integer(d * k.inv_ly);
        }
        return d;
    });
}

/// The difference i − j of the field (x, y, z) of the members j of a listed cluster: offsets
/// plus their clusters' origins in mixed precision, the fields' in double.
template <class P, bool Periodic, class E, class J>
[[gnu::always_inline]] inline Difference<typename P::V> difference(
    const PairConstants& k, const PairInputs<E>& in, const Particle<E>& I, const J& j, E ix, E iy,
    E iz, const E* x, const E* y, const E* z, int origin) {
    if constexpr (P::relative)
        return {origin_difference<Periodic>(k, in, I, j, origin) + (ix - j(x)),
                origin_difference<Periodic>(k, in, I, j, origin + 1) + (iy - j(y)),
                origin_difference<Periodic>(k, in, I, j, origin + 2) + (iz - j(z))};
    else
        return {ix - j(x), iy - j(y), iz - j(z)};
}

/// r_ij, its minimum image along the periodic axes (in double an axis that is not periodic has
/// L = 1/L = 0: its separation stays as it is, to the bit).
template <class P, bool Periodic, class E, class J>
[[gnu::always_inline]] inline Difference<typename P::V> separation(const PairConstants& k,
                                                                   const PairInputs<E>& in,
                                                                   const Particle<E>& I,
                                                                   const J& j) {
    Difference<typename P::V> d = difference<P, Periodic>(k, in, I, j, I.x, I.y, I.z, in.x, in.y,
                                                          in.z, ClusterOrigin::position);
    if constexpr (Periodic && !P::relative) {
        d.x -= k.lx * nearest_integer(d.x * k.inv_lx);
        d.y -= k.ly * nearest_integer(d.y * k.inv_ly);
    }
    return d;
}

/// v_ij.
template <class P, bool Periodic, class E, class J>
[[gnu::always_inline]] inline Difference<typename P::V> velocity_difference(const PairConstants& k,
                                                                            const PairInputs<E>& in,
                                                                            const Particle<E>& I,
                                                                            const J& j) {
    return difference<P, Periodic>(k, in, I, j, I.vx, I.vy, I.vz, in.vx, in.vy, in.vz,
                                   ClusterOrigin::velocity);
}

/// What a pair's terms need of the kernel (and, with stresses, of the viscosity): the first
/// stage of the pair loop, whose long chain (a division, the exp) the second does not wait on.
template <class V>
struct PairKernel {
    V F;   ///< (dW/dr)/r of eq. (4) at h_ij, truncated at r = κ h: ∇_i W_ij = F r_ij
    V pi;  ///< Π_ij of eq. (5) times viscosity_sign (stresses only)
    /// The same F at the step's start, r^n = r − dt v_ij (state pass of a first step, whose h
    /// is h^n): the kernel gradient of a^n, which the step's first half-kick applied
    V F_start;
};

/// (dW/dr)/r at r² and the pair's h: h_ij, or with `MeanKernel` the mean of the kernels at
/// h_i and h_j, each truncated at κ times its own h.
template <bool MeanKernel, class V, class E>
[[gnu::always_inline]] inline V kernel_factor(const PairConstants& k, V r2, E hi, V hj) {
    const V zero{};
    const E kappa2 = static_cast<E>(k.kappa2), one = 1;
    // F at 1/h, truncated at q² = r²/h² ≥ κ²
    auto truncated = [&](V inv_h) __attribute__((always_inline)) {
        const V q2 = r2 * (inv_h * inv_h);
        return where(q2 < kappa2, SuperGaussianKernel::derivative_over_r_at(q2, inv_h), zero);
    };
    if constexpr (MeanKernel)
        return 0.5 * (truncated(splat<V>(one / hi)) + truncated(one / hj));
    else
        return truncated(one / (0.5 * (hi + hj)));
}

/// The kernel of particle i with the members j of one listed cluster, one per lane; zero
/// beyond the cutoff (and, with `Masked`, outside `valid`).
template <class P, RatePass Pass, bool MeanKernel, bool Periodic, bool Masked, class E, class J,
          class Mask>
[[gnu::always_inline]] inline PairKernel<typename P::V> pair_kernel(const PairConstants& k,
                                                                    const PairInputs<E>& in,
                                                                    const Particle<E>& I,
                                                                    const J& j, Mask valid) {
    using V = typename P::V;
    const V zero{};
    const auto [dx, dy, dz] = separation<P, Periodic>(k, in, I, j);
    const V r2 = dx * dx + dy * dy + dz * dz;
    const V hj = j(in.h);
    const V hij = 0.5 * (I.h + hj);
    PairKernel<V> K;
    if constexpr (Pass == RatePass::state_and_start_bracket) {
        // and at the positions of the step's start: x^{n+1} = x^n + dt v^{n+1/2}
        const auto [dvx, dvy, dvz] = velocity_difference<P, Periodic>(k, in, I, j);
        const E dt = static_cast<E>(k.step_dt);
        const V dx0 = dx - dt * dvx, dy0 = dy - dt * dvy, dz0 = dz - dt * dvz;
        // (the two share 1/h: the compiler forms it once)
        K.F = kernel_factor<MeanKernel>(k, r2, I.h, hj);
        K.F_start = kernel_factor<MeanKernel>(k, dx0 * dx0 + dy0 * dy0 + dz0 * dz0, I.h, hj);
        if constexpr (Masked) K.F_start = where(valid, K.F_start, zero);
    } else {
        K.F = kernel_factor<MeanKernel>(k, r2, I.h, hj);
    }
    if constexpr (Masked) K.F = where(valid, K.F, zero);
    if constexpr (SumLayout<Pass>::stresses) {
        // (5) artificial viscosity, entering (2)-(3) like a pressure
        const auto [dvx, dvy, dvz] = velocity_difference<P, Periodic>(k, in, I, j);
        const V vr = dvx * dx + dvy * dy + dvz * dz;
        K.pi = k.viscosity(vr, r2, hij, splat<V>(I.c), j(in.c), splat<V>(I.rho), j(in.rho));
    }
    return K;
}

/// The terms of the pairs of particle i with the members j of one listed cluster, given their
/// kernel: i's side added to its lane sums `S`, and j's side to `js` (the same terms with m_i,
/// V_i for m_j, V_j, and −∇W for a; or nowhere). By `Pass` (RatePass):
/// - all: (1), (2), (3) with (5), and the velocity gradient of (8)–(9);
/// - state: (1) and the velocity gradient — no stress, no viscosity;
/// - accelerations: (2) with (5) at the present σ/ρ², and (3) with the bracket of both
///   half-kicks: ½ (σ/ρ²|ⁿ ∇Wⁿ + σ/ρ²|ⁿ⁺¹ ∇Wⁿ⁺¹), each with its own pair geometry, and Π ∇Wⁿ⁺¹.
template <class P, RatePass Pass, bool Periodic, class E, class J, class Sum, class JSums>
[[gnu::always_inline]] inline void pair_terms(const PairConstants& k, const PairInputs<E>& in,
                                              const Particle<E>& I, const J& j,
                                              PairKernel<typename P::V> K, LaneSums<Sum>& S,
                                              const JSums& js) {
    using L = SumLayout<Pass>;
    using V = typename P::V;
    const auto [dx, dy, dz] = separation<P, Periodic>(k, in, I, j);
    const V F = K.F;
    const auto [dvx, dvy, dvz] = velocity_difference<P, Periodic>(k, in, I, j);
    // What does not need the kernel is formed from r_ij: v_ij·∇W = F (v_ij·r_ij),
    // T·∇W = F (T·r_ij).
    const V vr = dvx * dx + dvy * dy + dvz * dz;
    const V mFj = j(in.mass) * F;
    [[maybe_unused]] const V mFi = I.mass * F;
    if constexpr (L::stresses) {
        const V pi_ij = K.pi;
        // (3) energy: du_i += ½ m_j T^αβ (v_j − v_i)^α ∇_i^β W (the same for j with m_i), and
        // its viscous part ½ m_j Π v_ij·∇W. The staggered scheme's step kicks the velocities
        // with aⁿ and aⁿ⁺¹, so the energy the bodies gain is that of both brackets, each with
        // the kernel gradient it was applied with: Tⁿ at rⁿ, hⁿ (in the state pass, below) and
        // Tⁿ⁺¹ at rⁿ⁺¹, hⁿ⁺¹ (here), times v_ij^{n+1/2} (one pair geometry for both halves would
        // leave an error of first order in dt, proportional to the strain made in the step).
        const V viscous = pi_ij * vr;  // Π_ij v_ij·r_ij
        if constexpr (Pass == RatePass::accelerations) {
            // (2) momentum in its two parts, a = a^σ + a^Π: the bracket σ_i/ρ_i² + σ_j/ρ_j²
            // applied to r_ij, a_i^σα += m_j T^αβ ∇_i^β W, a_j^σα −= m_i T^αβ ∇_i^β W, and
            // the viscosity's −Π_ij δ^αβ (the sum of the two after the loop)
            const TimesR<V> now =
                times_r(I.t[0] + j(in.txx), I.t[1] + j(in.tyy), I.t[2] + j(in.tzz),
                        I.t[3] + j(in.txy), I.t[4] + j(in.txz), I.t[5] + j(in.tyz), dx, dy, dz);
            accumulate(S.ax, mFj * now.x), accumulate(S.ay, mFj * now.y),
                accumulate(S.az, mFj * now.z);
            // Π's force, at (x^{n+1}, v^{n+1/2}), acts in the half-kicks on either side of
            // t^{n+1}, i.e. with v^{n+1}: its heat here with v_ij^{n+1/2}, the rest
            // (dt/2 a^{n+1}) after the step's forces are known, from its part of a
            const V pull = mFj * pi_ij;
            deduct(S.ax_visc, pull * dx), deduct(S.ay_visc, pull * dy),
                deduct(S.az_visc, pull * dz);
            if constexpr (JSums::adds) {
                js.subtract(L::ax, mFi * now.x);
                js.subtract(L::ay, mFi * now.y);
                js.subtract(L::az, mFi * now.z);
                const V push = mFi * pi_ij;
                js.add(L::ax_visc, push * dx);
                js.add(L::ay_visc, push * dy);
                js.add(L::az_visc, push * dz);
            }
            // The work of the bracket on v_ij: its half of the step's end is du; with the work
            // on dt a_ij it is the next step's first half-kick bracket — this pass's σ/ρ² and
            // kernel gradient (those of a^{n+1}) times v_ij^{n+3/2} = v_ij^{n+1/2} + dt
            // a_ij^{n+1}, here with a^n for a^{n+1}, which this pass is making: rate_pass books
            // the difference per particle (its sum over the particles exactly)
            const V now_v = now.x * dvx + now.y * dvy + now.z * dvz;
            const auto [dax, day, daz] = difference<P, Periodic>(
                k, in, I, j, I.ax, I.ay, I.az, in.ax, in.ay, in.az, ClusterOrigin::acceleration);
            const V now_a = now.x * dax + now.y * day + now.z * daz;
            accumulate(S.work, mFj * now_v), accumulate(S.kick_work, mFj * now_a);
            if constexpr (JSums::adds)
                js.add(L::work, mFi * now_v), js.add(L::kick_work, mFi * now_a);
        } else {
            // (2) momentum with the bracket of (2)-(3), σ_i/ρ_i² + σ_j/ρ_j² − Π δ, applied to
            // r_ij: a_i^α += m_j T^αβ ∇_i^β W, a_j^α −= m_i T^αβ ∇_i^β W
            const TimesR<V> t = times_r(I.t[0] + j(in.txx) - pi_ij, I.t[1] + j(in.tyy) - pi_ij,
                                        I.t[2] + j(in.tzz) - pi_ij, I.t[3] + j(in.txy),
                                        I.t[4] + j(in.txz), I.t[5] + j(in.tyz), dx, dy, dz);
            accumulate(S.ax, mFj * t.x), accumulate(S.ay, mFj * t.y), accumulate(S.az, mFj * t.z);
            const V work = t.x * dvx + t.y * dvy + t.z * dvz;
            deduct(S.du2, mFj * work);
            if constexpr (JSums::adds) {
                js.subtract(L::ax, mFi * t.x);
                js.subtract(L::ay, mFi * t.y);
                js.subtract(L::az, mFi * t.z);
                js.subtract(L::du2, mFi * work);
            }
        }
        accumulate(S.du_visc2, mFj * viscous);
        if constexpr (JSums::adds) js.add(L::du_visc2, mFi * viscous);
    }
    if constexpr (L::start_bracket) {
        // (3)'s bracket of the step's first half-kick: σ/ρ²|ⁿ (this pass's, of the step's
        // start) with the kernel gradient at rⁿ = r − dt v_ij^{n+1/2}, hⁿ (this pass's h)
        const E dt = static_cast<E>(k.step_dt);
        const V dx0 = dx - dt * dvx, dy0 = dy - dt * dvy, dz0 = dz - dt * dvz;
        const TimesR<V> start =
            times_r(I.t[0] + j(in.txx), I.t[1] + j(in.tyy), I.t[2] + j(in.tzz), I.t[3] + j(in.txy),
                    I.t[4] + j(in.txz), I.t[5] + j(in.tyz), dx0, dy0, dz0);
        const V work_F0 = K.F_start * (start.x * dvx + start.y * dvy + start.z * dvz);
        deduct(S.du_start2, j(in.mass) * work_F0);
        if constexpr (JSums::adds) js.subtract(L::du_start2, I.mass * work_F0);
    }
    if constexpr (L::state_rates) {
        // (1) continuity: dρ_i/dt += m_j v_ij·∇_i W (the sign applied after the loop)
        accumulate(S.drho, mFj * vr);
        // (8)-(9): G_i^αβ += V_j (v_j − v_i)^α ∇_i^β W, G_j^αβ += V_i (v_i − v_j)^α ∇_j^β W:
        // the same product with V_i
        const V d[3] = {dx, dy, dz}, dv[3] = {dvx, dvy, dvz};
        const V fv = j(in.vol) * F;
        for (int b = 0; b < 3; ++b) {
            const V g = fv * d[b];
            for (int a = 0; a < 3; ++a) deduct(S.g[3 * a + b], dv[a] * g);
        }
        if constexpr (JSums::adds) {
            js.add(L::drho, mFi * vr);
            const V fvi = I.vol * F;
            for (int b = 0; b < 3; ++b) {
                const V g = fvi * d[b];
                for (int a = 0; a < 3; ++a) js.subtract(L::g + 3 * a + b, dv[a] * g);
            }
        }
    }
}

/// Both stages for one listed cluster.
template <class P, RatePass Pass, bool MeanKernel, bool Periodic, bool Masked, class E, class J,
          class Mask, class Sum, class JSums>
[[gnu::always_inline]] inline void add_pairs(const PairConstants& k, const PairInputs<E>& in,
                                             const Particle<E>& I, const J& j, Mask valid,
                                             LaneSums<Sum>& S, const JSums& js) {
    const auto K = pair_kernel<P, Pass, MeanKernel, Periodic, Masked>(k, in, I, j, valid);
    pair_terms<P, Pass, Periodic>(k, in, I, j, K, S, js);
}

/// `count` vectors of listed clusters against particle i, unmasked, in precision Q: vector v's
/// clusters `cluster_of(v)` (FullCluster, PackedClusters or TwoClusters), `sums_of(v)` where its
/// j side goes. The state pass computes them in blocks of `Block`, the kernels of a block first
/// (their chains, a division and the exp, independent of each other), then its terms — the same
/// operations in the same order of summation, so the same bits; the 432k state pass 84–86 →
/// 79–83 ms (two threads, alternating; docs/performance-history.md). The accelerations pass,
/// whose loop is longer, takes its vectors one at a time: in blocks its terms would load j's
/// fields again and it was 9 % slower.
template <class Q, RatePass Pass, bool MeanKernel, bool Periodic, std::ptrdiff_t Block, class E,
          class Sum, class ClusterOf, class SumsOf>
[[gnu::always_inline]] inline void add_vectors(const PairConstants& k, const PairInputs<E>& in,
                                               const Particle<E>& I, std::ptrdiff_t count,
                                               LaneSums<Sum>& S, const ClusterOf& cluster_of,
                                               const SumsOf& sums_of) {
    const auto none = typename Q::V{} < E(0);  // unmasked
    if constexpr (Pass == RatePass::state) {
        PairKernel<typename Q::V> K[Block];
        for (std::ptrdiff_t v = 0; v < count;) {
            const std::ptrdiff_t n = std::min(Block, count - v);
            for (std::ptrdiff_t b = 0; b < n; ++b)
                K[b] = pair_kernel<Q, Pass, MeanKernel, Periodic, false>(k, in, I,
                                                                         cluster_of(v + b), none);
            for (std::ptrdiff_t b = 0; b < n; ++b)
                pair_terms<Q, Pass, Periodic>(k, in, I, cluster_of(v + b), K[b], S, sums_of(v + b));
            v += n;
        }
    } else {
        for (std::ptrdiff_t v = 0; v < count; ++v)
            add_pairs<Q, Pass, MeanKernel, Periodic, false>(k, in, I, cluster_of(v), none, S,
                                                            sums_of(v));
    }
}

/// The listed full clusters [first, last) of particle i: `cluster(e)` the cluster of entry e
/// (FullCluster or PackedClusters), `sums(e)` where its j side goes; one vector each, in blocks
/// of 16 in the state pass (add_vectors). In mixed precision the full clusters go two to a
/// vector of 16 floats (TwoClusters, MixedWidePairs; blocks of 8), an odd last one alone.
template <class P, RatePass Pass, bool MeanKernel, bool Periodic, class E, class Entry, class Sum,
          class ClusterOf, class SumsOf>
[[gnu::always_inline]] inline void add_listed(const PairConstants& k, const PairInputs<E>& in,
                                              const Particle<E>& I, const Entry* first,
                                              const Entry* last, LaneSums<Sum>& S,
                                              const ClusterOf& cluster, const SumsOf& sums) {
    const auto one = [&](const Entry* e) __attribute__((always_inline)) {
        return [&, e ](std::ptrdiff_t v) __attribute__((always_inline)) {
            return cluster(e[v]);
        };
    };
    const auto one_sums = [&](const Entry* e) __attribute__((always_inline)) {
        return [&, e ](std::ptrdiff_t v) __attribute__((always_inline)) {
            return sums(e[v]);
        };
    };
    if constexpr (P::relative && std::is_same_v<Entry, std::uint32_t>) {
        const std::ptrdiff_t pairs = (last - first) / 2;
        add_vectors<MixedWidePairs, Pass, MeanKernel, Periodic, 8>(
            k, in, I, pairs, S,
            [&](std::ptrdiff_t v) __attribute__((always_inline)) {
                const auto a = cluster(first[2 * v]), b = cluster(first[2 * v + 1]);
                return TwoClusters{a.first, b.first, a.index, b.index};
            },
            [&](std::ptrdiff_t v) __attribute__((always_inline)) {
                return TwoClusterJSums{sums(first[2 * v]).to, sums(first[2 * v + 1]).to};
            });
        const Entry* const odd = first + 2 * pairs;
        add_vectors<P, Pass, MeanKernel, Periodic, 16>(k, in, I, last - odd, S, one(odd),
                                                       one_sums(odd));
    } else {
        add_vectors<P, Pass, MeanKernel, Periodic, 16>(k, in, I, last - first, S, one(first),
                                                       one_sums(first));
    }
}

/// The eight lanes' partial sums added up, in a fixed order.
[[gnu::always_inline]] inline double lane_sum(Lanes v) {
    using Half = double __attribute__((vector_size(lane_count / 2 * sizeof(double))));
    using Quarter = double __attribute__((vector_size(lane_count / 4 * sizeof(double))));
    const Half h =
        __builtin_shufflevector(v, v, 0, 1, 2, 3) + __builtin_shufflevector(v, v, 4, 5, 6, 7);
    const Quarter q = __builtin_shufflevector(h, h, 0, 1) + __builtin_shufflevector(h, h, 2, 3);
    return q[0] + q[1];
}

/// The members of owned cluster c against their lists: each member against its own cluster
/// (its side only), its pair entries (full clusters, both sides; packed ones two to a vector)
/// and its other entries (partial owned clusters, both sides; ghost clusters, its side only),
/// then its sums.
template <class P, RatePass Pass, bool MeanKernel, bool Periodic, class E>
[[gnu::always_inline]] inline void cluster_rates(const PairConstants& constants,
                                                 const PairInputs<E>& inputs,
                                                 const neighbors::VerletList& list, std::uint32_t c,
                                                 double* sums) {
    using L = SumLayout<Pass>;
    using V = typename P::V;
    // Local copies, which no store of a sum can change: kept in registers.
    const PairConstants k = constants;
    const PairInputs<E> in = inputs;
    const V lane = lane_index<V>();
    const neighbors::Cluster C = list.cluster(c);
    for (std::uint32_t l = 0; l < C.count; ++l) {
        const std::size_t i = C.first + l;
        const Particle<E> I = load_particle<Pass>(in, i, c);
        LaneSums<SumOf<P>> S{};
        const auto none = lane < E(0);  // unmasked
        // its own cluster, its side only (the pair with a member is added from both sides)
        if (C.full())
            add_pairs<P, Pass, MeanKernel, Periodic, false>(k, in, I, FullCluster<V>{C.first, c},
                                                            none, S, NoJSums{});
        else
            add_pairs<P, Pass, MeanKernel, Periodic, true>(
                k, in, I, PartialCluster<V>{C.first, C.count, c}, lane < static_cast<E>(C.count), S,
                NoJSums{});
        add_listed<P, Pass, MeanKernel, Periodic>(
            k, in, I, list.pairs_begin(i), list.pairs_end(i), S,
            [&](std::uint32_t e) __attribute__((always_inline)) {
                return FullCluster<V>{list.cluster(e).first, e};
            },
            [&](std::uint32_t e)
                __attribute__((always_inline)) { return ClusterJSums{L::at(sums, e, 0)}; });
        add_listed<P, Pass, MeanKernel, Periodic>(
            k, in, I, list.packed_begin(i), list.packed_end(i), S,
            [&](const neighbors::PackedPair& e) __attribute__((always_inline)) {
                return PackedClusters<V>{list.cluster(e.first).first, list.cluster(e.second).first,
                                         e.first, e.second, first_lanes_mask<V>(e.first_lanes)};
            },
            [&](const neighbors::PackedPair& e) __attribute__((always_inline)) {
                const MaskOf<Lanes> from_first = first_lanes_mask<Lanes>(e.first_lanes);
                return PackedJSums{L::at(sums, e.first, 0), L::at(sums, e.second, 0), from_first,
                                   ~from_first};
            });
        for (const std::uint32_t* e = list.others_begin(i); e != list.others_end(i); ++e) {
            const neighbors::Cluster D = list.cluster(*e);
            const auto valid = lane < static_cast<E>(D.count);
            const PartialCluster<V> J{D.first, D.count, *e};
            if (D.owned)
                add_pairs<P, Pass, MeanKernel, Periodic, true>(k, in, I, J, valid, S,
                                                               ClusterJSums{L::at(sums, *e, 0)});
            else
                add_pairs<P, Pass, MeanKernel, Periodic, true>(k, in, I, J, valid, S, NoJSums{});
        }
        auto add = [&](std::size_t field, SumOf<P> v) __attribute__((always_inline)) {
            L::at(sums, c, field)[l] += lane_sum(widen(v));
        };
        if constexpr (L::stresses) {
            add(L::ax, S.ax), add(L::ay, S.ay), add(L::az, S.az), add(L::du_visc2, S.du_visc2);
            if constexpr (L::next_bracket)
                add(L::work, S.work), add(L::kick_work, S.kick_work);
            else
                add(L::du2, S.du2);
        }
        if constexpr (L::viscous_acceleration)
            add(L::ax_visc, S.ax_visc), add(L::ay_visc, S.ay_visc), add(L::az_visc, S.az_visc);
        if constexpr (L::state_rates) {
            add(L::drho, S.drho);
            for (std::size_t a = 0; a < 9; ++a) add(L::g + a, S.g[a]);
        }
        if constexpr (L::start_bracket) add(L::du_start2, S.du_start2);
    }
}

/// One owned cluster's rates, compiled for each instruction set, per precision, pass and model
/// option.
template <class P>
using ClusterRates = void (*)(const PairConstants&, const PairInputs<typename P::E>&,
                              const neighbors::VerletList&, std::uint32_t, double*);

template <class P, RatePass Pass, bool MeanKernel, bool Periodic>
TRIBOSPH_TARGET_CLONES void cluster_rates_of(const PairConstants& k,
                                             const PairInputs<typename P::E>& in,
                                             const neighbors::VerletList& list, std::uint32_t c,
                                             double* sums) {
    cluster_rates<P, Pass, MeanKernel, Periodic>(k, in, list, c, sums);
}

template <class P, RatePass Pass>
ClusterRates<P> select_for_pass(const SphModel& m) {
    const bool mean_kernel = m.smoothing == PairSmoothing::mean_kernel;
    if (m.periodic.any())
        return mean_kernel ? cluster_rates_of<P, Pass, true, true>
                           : cluster_rates_of<P, Pass, false, true>;
    return mean_kernel ? cluster_rates_of<P, Pass, true, false>
                       : cluster_rates_of<P, Pass, false, false>;
}

/// The pass over the pairs: the sums zeroed, the slabs of owned clusters computed (even ones,
/// then odd ones: a slab adds to itself and the next one only; within a parity the largest
/// first), and the rates written from the sums (zero for ghosts).
template <class P, RatePass Pass>
void rate_pass(const SphModel& m, const particles::ParticleState& s,
               const particles::ParticleTags& tags, const PairInputs<typename P::E>& in,
               const neighbors::VerletList& list, particles::Rates& r, double* sums, double step_dt,
               particles::DerivedFields& d) {
    using L = SumLayout<Pass>;
    const std::size_t n = s.size(), clusters = list.cluster_count();
    const auto period = [&](int axis) { return m.periodic.length[axis]; };
    const auto inverse = [&](int axis) {
        return m.periodic.enabled(axis) ? 1.0 / m.periodic.length[axis] : 0.0;
    };
    const PairConstants k{m.kappa * m.kappa,
                          step_dt,
                          period(0),
                          inverse(0),
                          period(1),
                          inverse(1),
                          {m.viscosity_sign * m.av_A, m.viscosity_sign * m.av_B, m.av_eps}};
    const ClusterRates<P> rates_of = select_for_pass<P, Pass>(m);
#pragma omp parallel if (n >= particles::parallel_threshold)
    {
#pragma omp for schedule(static)
        for (std::size_t c = 0; c < clusters; ++c)
            for (std::size_t f = 0; f < L::count * lane_count; ++f) L::at(sums, c, 0)[f] = 0.0;
        {
            const FlushDenormals flush(P::relative);
            for (std::size_t parity = 0; parity < 2; ++parity) {
                const std::vector<std::uint32_t>& order = list.slabs_by_work(parity);
#pragma omp for schedule(dynamic, 1)
                for (std::size_t q = 0; q < order.size(); ++q)
                    for (const std::uint32_t* c = list.slab_begin(order[q]);
                         c != list.slab_end(order[q]); ++c)
                        rates_of(k, in, list, *c, sums);
            }
        }
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t c = list.cluster_of(i);
            const std::size_t l = i - list.cluster(c).first;
            const bool owned = tags.owned[i] != 0;  // ghosts: no rates
            auto sum = [&](std::size_t field) { return owned ? L::at(sums, c, field)[l] : 0.0; };
            if constexpr (L::next_bracket) {
                // A_i, this pass's a without the viscosity: Σ_j m_j F (σ/ρ²)_ij r_ij
                const double Ax = sum(L::ax), Ay = sum(L::ay), Az = sum(L::az);
                d.ax_stress[i] = Ax, d.ay_stress[i] = Ay, d.az_stress[i] = Az;
                // The pairs took a^n for a^{n+1}: missing is −dt Σ_j m_j F (σ/ρ²)_ij r_ij·(Δa_i −
                // Δa_j), Δa = a^{n+1} − a^n, whose sum over the particles weighted by m_i is
                // −2 dt Σ_i m_i Δa_i·A_i (the pair terms are antisymmetric): booked on each
                // particle, +2 dt a^n_i·A_i here and −2 dt a^{n+1}_i·A_i once a^{n+1} is complete
                // (integrate::close_staggered_step). The total is exact; what moves between
                // neighbours is of second order, dt Δa.
                const double work = sum(L::work), viscous = sum(L::du_visc2);
                const double next = 2.0 * step_dt * (r.ax[i] * Ax + r.ay[i] * Ay + r.az[i] * Az) -
                                    (work + step_dt * sum(L::kick_work));
                // the end bracket's half (2 du: −½ work + Π's heat), du_start (of the step
                // before, or of the state pass of a first step) the whole start bracket, which
                // enters with the same ½
                r.du[i] = 0.5 * ((viscous - 0.5 * work) + 0.5 * r.du_start[i]);
                r.du_start[i] = next;
            } else if constexpr (L::stresses) {
                r.du[i] = 0.5 * sum(L::du2);
            }
            if constexpr (L::viscous_acceleration) {
                r.ax[i] = sum(L::ax) + sum(L::ax_visc), r.ay[i] = sum(L::ay) + sum(L::ay_visc);
                r.az[i] = sum(L::az) + sum(L::az_visc);
            } else if constexpr (L::stresses) {
                r.ax[i] = sum(L::ax), r.ay[i] = sum(L::ay), r.az[i] = sum(L::az);
            }
            if constexpr (L::stresses) r.du_visc[i] = 0.5 * sum(L::du_visc2);
            if constexpr (L::start_bracket) r.du_start[i] = sum(L::du_start2);
            if constexpr (L::viscous_acceleration) {
                d.ax_visc[i] = sum(L::ax_visc), d.ay_visc[i] = sum(L::ay_visc);
                d.az_visc[i] = sum(L::az_visc);
            }
            if constexpr (L::state_rates) {
                r.drho[i] = m.continuity_sign * sum(L::drho);
                // (7) Jaumann-rotated Hooke's law
                Mat9 G;
                for (std::size_t a = 0; a < 9; ++a) G[a] = sum(L::g + a);
                const Sym6 S{s.sxx[i], s.syy[i], s.szz[i], s.sxy[i], s.sxz[i], s.syz[i]};
                const Sym6 dS = deviatoric_stress_rate(G, S, m.of(tags.body[i]).shear_modulus);
                r.dsxx[i] = dS[0], r.dsyy[i] = dS[1], r.dszz[i] = dS[2];
                r.dsxy[i] = dS[3], r.dsxz[i] = dS[4], r.dsyz[i] = dS[5];
            }
        }
    }
}

/// h = η (m/ρ)^{1/3} of `count` particles, compiled for each instruction set. Every particle goes
/// through the same lane code (the last block padded), so that its h does not depend on where a
/// thread's share begins.
TRIBOSPH_TARGET_CLONES void smoothing_lengths(const SphModel& m, const double* mass,
                                              const double* rho, double* h, std::size_t count) {
    for (std::size_t i = 0; i < count; i += lane_count) {
        const std::size_t k = std::min(lane_count, count - i);
        Lanes ml, rl;
        for (std::size_t l = 0; l < lane_count; ++l)
            ml[l] = l < k ? mass[i + l] : 1.0, rl[l] = l < k ? rho[i + l] : 1.0;
        const Lanes hl = smoothing_length(m, ml, rl);
        for (std::size_t l = 0; l < k; ++l) h[i + l] = hl[l];
    }
}

}  // namespace

void update_derived_fields(const SphModel& m, const particles::ParticleState& s,
                           const particles::ParticleTags& tags, particles::DerivedFields& d) {
    const std::size_t n = s.size();
#pragma omp parallel if (n >= particles::parallel_threshold)
    {
        {  // this thread's share of h, in the vector width of the CPU
            const auto [first, last] = particles::thread_share(n);
            smoothing_lengths(m, tags.mass.data() + first, s.rho.data() + first, d.h.data() + first,
                              last - first);
        }
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            const auto [p, c] = equation_of_state(m, tags.body[i], s.rho[i], s.u[i]);
            d.p[i] = p;
            d.c[i] = c;
            d.vol[i] = tags.mass[i] / s.rho[i];
            const double inv_rho2 = 1.0 / (s.rho[i] * s.rho[i]);
            d.txx[i] = (s.sxx[i] - p) * inv_rho2;
            d.tyy[i] = (s.syy[i] - p) * inv_rho2;
            d.tzz[i] = (s.szz[i] - p) * inv_rho2;
            d.txy[i] = s.sxy[i] * inv_rho2;
            d.txz[i] = s.sxz[i] * inv_rho2;
            d.tyz[i] = s.syz[i] * inv_rho2;
        }
    }
}

void RateWorkspace::resize(std::size_t clusters) {
    constexpr std::size_t align = 64 / sizeof(double);
    const std::size_t size = clusters * fields * lane_count;
    if (storage_.size() < size + align) storage_.assign(size + align, 0.0);
    const auto at = reinterpret_cast<std::uintptr_t>(storage_.data()) / sizeof(double);
    sums_ = storage_.data() + (align - at % align) % align;
}

namespace {

/// The pass `pass` in precision P.
template <class P>
void run_pass(const SphModel& m, const particles::ParticleState& s,
              const particles::ParticleTags& tags, const PairInputs<typename P::E>& in,
              const neighbors::VerletList& list, particles::Rates& r, RatePass pass, double* sums,
              double step_dt, particles::DerivedFields& d) {
    switch (pass) {
        case RatePass::state:
            return rate_pass<P, RatePass::state>(m, s, tags, in, list, r, sums, step_dt, d);
        case RatePass::state_and_start_bracket:
            return rate_pass<P, RatePass::state_and_start_bracket>(m, s, tags, in, list, r, sums,
                                                                   step_dt, d);
        case RatePass::accelerations:
            return rate_pass<P, RatePass::accelerations>(m, s, tags, in, list, r, sums, step_dt, d);
        default:
            return rate_pass<P, RatePass::all>(m, s, tags, in, list, r, sums, step_dt, d);
    }
}

}  // namespace

void compute_sph_rates(const SphModel& m, const particles::ParticleState& s,
                       const particles::ParticleTags& tags, particles::DerivedFields& d,
                       const neighbors::VerletList& list, particles::Rates& r, RatePass pass,
                       RateWorkspace& ws, double step_dt) {
    static_assert(neighbors::Cluster::capacity == lane_count);
    ws.resize(list.cluster_count());
    if (m.mixed_precision) {
        const bool stresses = pass == RatePass::all || pass == RatePass::accelerations;
        const PairInputs<float> in =
            ws.mixed().fill(s, tags, d, r, list, stresses, pass == RatePass::accelerations);
        return run_pass<MixedPairs>(m, s, tags, in, list, r, pass, ws.sums(), step_dt, d);
    }
    const PairInputs<double> in{
        s.x.data(),   s.y.data(),       s.z.data(),   s.vx.data(),  s.vy.data(),  s.vz.data(),
        s.rho.data(), tags.mass.data(), d.h.data(),   d.c.data(),   d.vol.data(), d.txx.data(),
        d.tyy.data(), d.tzz.data(),     d.txy.data(), d.txz.data(), d.tyz.data(), r.ax.data(),
        r.ay.data(),  r.az.data(),      nullptr};
    run_pass<DoublePairs>(m, s, tags, in, list, r, pass, ws.sums(), step_dt, d);
}

void compute_sph_rates(const SphModel& m, const particles::ParticleState& s,
                       const particles::ParticleTags& tags, particles::DerivedFields& d,
                       const neighbors::VerletList& list, particles::Rates& r, RatePass pass) {
    RateWorkspace ws;
    compute_sph_rates(m, s, tags, d, list, r, pass, ws, 0.0);
}

}  // namespace tribosph::sph
