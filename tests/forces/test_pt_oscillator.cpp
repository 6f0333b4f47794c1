// One slider particle on the Prandtl–Tomlinson spring (11) with the dissipation (10), advanced
// by the project's kick–drift–kick leapfrog (integrate::kick/drift/copy_kicked_fields, the same
// sequence as integrate::Simulation::step, SPEC §5) with forces::add_external_accelerations,
// against the analytic damped oscillator. With ξ = x − x0 − V t:
//   m ξ'' = −K ξ − m γ ξ',   ξ(t) = e^{−γt/2} (ξ0 cos ω_d t + (γ ξ0 / 2ω_d) sin ω_d t),
//   ω_d = sqrt(K/m − γ²/4),  for ξ(0) = ξ0, x'(0) = V.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>

#include "forces/external_forces.hpp"
#include "forces/force_model.hpp"
#include "integrate/leapfrog.hpp"
#include "particles/particle_state.hpp"
#ifdef _OPENMP
#include <omp.h>
#endif

namespace tribosph::forces {
namespace {

struct Oscillator {
    double mass;   ///< [kg]
    double K;      ///< [N/m]
    double gamma;  ///< [1/s]
    double V;      ///< drive velocity [m/s]
    double xi0;    ///< initial stretch x − x0 [m]

    double omega0() const { return std::sqrt(K / mass); }
    double omega_d() const { return std::sqrt(K / mass - 0.25 * gamma * gamma); }
    double period() const { return 2.0 * std::numbers::pi / omega_d(); }
    double xi(double t) const {
        const double wd = omega_d();
        return std::exp(-0.5 * gamma * t) *
               (xi0 * std::cos(wd * t) + 0.5 * gamma * xi0 / wd * std::sin(wd * t));
    }
};

std::string sci(double v) {
    std::ostringstream os;
    os << std::setprecision(4) << std::scientific << v;
    return os.str();
}

constexpr double kX0 = 3e-6, kY0 = 1e-6, kZ0 = 2e-6;  // anchor at t = 0 [m]

/// Runs the one-particle loops on one OpenMP thread for its lifetime: tens of thousands of
/// parallel regions over a single particle would otherwise be dominated by thread barriers
/// (seconds per test on a loaded machine). Restores the previous setting.
class SingleThread {
  public:
#ifdef _OPENMP
    SingleThread() : saved_(omp_get_max_threads()) {
        omp_set_num_threads(1);
    }
    ~SingleThread() {
        omp_set_num_threads(saved_);
    }

  private:
    int saved_;
#endif
};

/// Integrates `steps` KDK steps of size dt and returns max_t |ξ_num − ξ_exact| / |ξ0|, sampled
/// at every step. Also checks that y and z stay at their anchors.
double max_relative_error(const Oscillator& o, double dt, long steps) {
    const SingleThread single_thread;
    particles::ParticleState s, half;
    s.resize(1);
    particles::ParticleTags tags;
    tags.mass = {o.mass};
    tags.x0 = {kX0};
    tags.y0 = {kY0};
    tags.z0 = {kZ0};
    tags.body = {particles::Body::slider};
    tags.layer = {0};
    tags.fixed = {0};
    tags.slider_bottom = {0};
    tags.slider_top = {0};
    particles::Rates r;
    r.resize(1);
    s.rho = {7860.0};
    s.x = {kX0 + o.xi0};
    s.y = {kY0};
    s.z = {kZ0};
    s.vx = {o.V};

    ForceModel m{};
    m.velocity = o.V;
    m.K = o.K;
    m.gamma_dis = o.gamma;
    m.k_interface = {0, 0, 0};
    m.range = InterfaceRange::pair_h;
    m.load = 0.0;
    m.load_on_top_layer = false;
    tags.own_all();
    distribute_load(m, tags);

    auto evaluate = [&] {
        r.ax = {0.0};
        r.ay = {0.0};
        r.az = {0.0};
        add_external_accelerations(m, s, tags, r);
    };
    evaluate();
    double worst = 0;
    for (long n = 1; n <= steps; ++n) {
        // SPEC §5 / Simulation::step: half-kick, drift, predict the full-step v, evaluate the
        // rates there, second half-kick from the half-step values.
        const double t0 = s.time;
        integrate::kick(s, r, tags, 0.5 * dt, true);
        integrate::drift(s, tags, dt);
        integrate::kick_into(s, r, tags, 0.5 * dt, true, half);
        integrate::swap_kicked_fields(s, half);
        s.time = t0 + dt;
        evaluate();
        integrate::swap_kicked_fields(s, half);
        integrate::kick(s, r, tags, 0.5 * dt, true);

        const double t = static_cast<double>(n) * dt;
        const double xi_num = s.x[0] - kX0 - o.V * t;
        worst = std::max(worst, std::abs(xi_num - o.xi(t)) / std::abs(o.xi0));
    }
    EXPECT_NEAR(s.y[0], kY0, 1e-20);
    EXPECT_NEAR(s.z[0], kZ0, 1e-20);
    return worst;
}

/// A CG particle of N_l = 3000 (M_CG = 5.0076e-15 kg) on the paper's K = 0.051 N/m, with the
/// damping raised to ζ = γ/(2ω0) = 0.1 so that the decay is visible over a few periods.
Oscillator underdamped(double V) {
    Oscillator o{5.0076e-15, 0.051, 0.0, V, 1e-8};
    o.gamma = 0.2 * o.omega0();  // ≈ 6.4e5 1/s
    return o;
}

TEST(PtOscillator, UnderdampedMatchesAnalyticSolution) {
    const Oscillator o = underdamped(100.0);
    const double dt = o.period() / 2000.0;
    const double err = max_relative_error(o, dt, 5 * 2000);  // five periods
    EXPECT_LT(err, 1e-4) << "max |ξ − ξ_exact| / ξ0 over 5 periods";
    RecordProperty("max_rel_error", sci(err));
    // Not vacuous: half a period on, ξ ≈ −ξ0 e^{−γT/4} ≈ −0.73 ξ0, after 5 periods ≈ 0.043 ξ0.
    EXPECT_LT(o.xi(0.5 * o.period()), -0.5 * o.xi0);
    EXPECT_NEAR(o.xi(5.0 * o.period()), o.xi0 * std::exp(-2.5 * o.gamma * o.period()),
                1e-12 * o.xi0);
}

TEST(PtOscillator, ZeroDriveVelocity) {
    // V = 0: the anchor stays put and the dissipation pulls toward rest.
    const Oscillator o = underdamped(0.0);
    const double err = max_relative_error(o, o.period() / 2000.0, 5 * 2000);
    EXPECT_LT(err, 1e-4);
    RecordProperty("max_rel_error", sci(err));
}

TEST(PtOscillator, PaperDampingNearlyUndamped) {
    // The paper's γ_dis = 1e3 1/s: ζ ≈ 1.6e-4, a nearly free oscillation of period 1.9688 µs.
    const Oscillator o{5.0076e-15, 0.051, 1000.0, 100.0, 1e-8};
    EXPECT_NEAR(o.period(), 1.96883e-6, 1e-5 * 1.96883e-6);
    const double err = max_relative_error(o, o.period() / 2000.0, 4 * 2000);
    EXPECT_LT(err, 1e-4);
    RecordProperty("max_rel_error", sci(err));
}

TEST(PtOscillator, SecondOrderInDt) {
    // Halving dt cuts the error by ~4 (the KDK leapfrog is second order, also with the
    // velocity-dependent dissipation evaluated at the predicted velocity).
    const Oscillator o = underdamped(100.0);
    const double T = o.period();
    const double e1 = max_relative_error(o, T / 200.0, 3 * 200);
    const double e2 = max_relative_error(o, T / 400.0, 3 * 400);
    const double e3 = max_relative_error(o, T / 800.0, 3 * 800);
    EXPECT_GT(e1, 1e-5);  // the coarse step has a measurable error
    RecordProperty("error_T200_T400_T800", sci(e1) + " " + sci(e2) + " " + sci(e3));
    EXPECT_NEAR(e1 / e2, 4.0, 0.4) << "e(T/200) = " << e1 << ", e(T/400) = " << e2;
    EXPECT_NEAR(e2 / e3, 4.0, 0.4) << "e(T/400) = " << e2 << ", e(T/800) = " << e3;
}

}  // namespace
}  // namespace tribosph::forces
