// One slider particle on the Prandtl–Tomlinson spring (11) with the dissipation (10), advanced
// by the project's kick–drift–kick leapfrog (integrate::kick/drift/copy_kicked_fields, the same
// sequence as integrate::Simulation::step, SPEC §5) with forces::add_external_accelerations,
// against the analytic damped oscillator. With ξ = x − x0 − V t:
//   m ξ'' = −K ξ − m γ ξ',   ξ(t) = e^{−γt/2} (ξ0 cos ω_d t + (γ ξ0 / 2ω_d) sin ω_d t),
//   ω_d = sqrt(K/m − γ²/4),  for ξ(0) = ξ0, x'(0) = V.
// And the drive's ramp (drive.ramp_ns): a particle started at rest at its anchor while the
// anchor's velocity rises from 0 to V over t_r (acceleration a = V/t_r) follows, with ξ = x − x0
// − D(t) and γ = 0, m ξ'' = −K ξ − m a: ξ = −(a/ω²)(1 − cos ωt); after the ramp it oscillates
// about its anchor with the amplitude (2a/ω²)|sin(ω t_r/2)|, zero for a ramp of one period.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>

#include "analysis/energy_ledger.hpp"
#include "analysis/observables.hpp"
#include "forces/external_forces.hpp"
#include "forces/force_model.hpp"
#include "integrate/leapfrog.hpp"
#include "particles/particle_state.hpp"
#include "single_thread.hpp"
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

/// The one-particle loops run on one OpenMP thread: tens of thousands of parallel regions over
/// a single particle would otherwise be dominated by thread barriers.
using testing_support::SingleThread;

/// One slider particle of mass `o.mass` anchored at (kX0, kY0, kZ0), owned.
particles::ParticleTags one_particle_tags(const Oscillator& o) {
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
    tags.own_all();
    return tags;
}

/// Integrates `steps` KDK steps of size dt and returns max_t |ξ_num − ξ_exact| / |ξ0|, sampled
/// at every step. Also checks that y and z stay at their anchors.
double max_relative_error(const Oscillator& o, double dt, long steps) {
    const SingleThread single_thread;
    particles::ParticleState s, half;
    s.resize(1);
    particles::ParticleTags tags = one_particle_tags(o);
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

TEST(DriveRamp, VelocityAndTravel) {
    ForceModel m{};
    m.velocity = 10.0;
    m.start_velocity = 0.0;
    m.ramp_duration = 2.0;
    EXPECT_DOUBLE_EQ(m.start_duration(), 2.0);
    EXPECT_DOUBLE_EQ(m.drive_velocity(0.0), 0.0);
    EXPECT_DOUBLE_EQ(m.drive_velocity(1.0), 5.0);
    EXPECT_DOUBLE_EQ(m.drive_velocity(3.0), 10.0);
    EXPECT_DOUBLE_EQ(m.drive_travel(1.0), 2.5);  // ½ a t², a = 5
    EXPECT_DOUBLE_EQ(m.drive_travel(2.0), 10.0);
    EXPECT_DOUBLE_EQ(m.drive_travel(3.0), 20.0);
    // A slider started at V has nothing to ramp; without a ramp the travel is V t, bit for bit.
    m.start_velocity = 10.0;
    EXPECT_DOUBLE_EQ(m.start_duration(), 0.0);
    EXPECT_DOUBLE_EQ(m.drive_velocity(0.5), 10.0);
    m.start_velocity = 0.0;
    m.ramp_duration = 0.0;
    for (const double t : {0.0, 1e-9, 3.7e-7, 1.234567e-5}) {
        EXPECT_EQ(m.drive_travel(t), m.velocity * t);
        EXPECT_EQ(m.drive_velocity(t), m.velocity);
    }
}

/// One slider particle started at rest at its anchor with the drive ramped from 0 to o.V over
/// `ramp`, integrated as above, with the run's energy ledger (analysis::observe +
/// EnergyLedger) after every step.
struct RampRun {
    double amplitude_after;  ///< largest |ξ| after the ramp [m]
    double balance_error;    ///< max_t |ΔE_kin + ΔE_spring − W_drive − W_dis| / max_t |term|
};

RampRun run_ramp(const Oscillator& o, double ramp, double dt, long steps) {
    const SingleThread single_thread;
    particles::ParticleState s, half;
    s.resize(1);
    particles::ParticleTags tags = one_particle_tags(o);
    particles::Rates r;
    r.resize(1);
    s.rho = {7860.0};
    s.x = {kX0};
    s.y = {kY0};
    s.z = {kZ0};

    ForceModel m{};
    m.velocity = o.V;
    m.start_velocity = 0.0;
    m.ramp_duration = ramp;
    m.K = o.K;
    m.gamma_dis = o.gamma;
    m.k_interface = {0, 0, 0};
    m.range = InterfaceRange::pair_h;
    distribute_load(m, tags);

    auto evaluate = [&] {
        r.ax = {0.0};
        r.ay = {0.0};
        r.az = {0.0};
        add_external_accelerations(m, s, tags, r);
    };
    evaluate();
    const analysis::Observables first = analysis::observe(m, s, tags, r);
    analysis::EnergyLedger ledger;
    ledger.start(first);
    RampRun result{0.0, 0.0};
    double worst_miss = 0, scale = 0;
    for (long n = 1; n <= steps; ++n) {
        const double t0 = s.time;
        integrate::kick(s, r, tags, 0.5 * dt, true);
        integrate::drift(s, tags, dt);
        integrate::kick_into(s, r, tags, 0.5 * dt, true, half);
        integrate::swap_kicked_fields(s, half);
        s.time = t0 + dt;
        evaluate();
        integrate::swap_kicked_fields(s, half);
        integrate::kick(s, r, tags, 0.5 * dt, true);

        const analysis::Observables now = analysis::observe(m, s, tags, r);
        ledger.advance(now, dt);
        const double terms[] = {now.kinetic - first.kinetic, now.spring - first.spring,
                                ledger.work_drive(), ledger.work_dissipation()};
        for (const double term : terms) scale = std::max(scale, std::abs(term));
        worst_miss = std::max(worst_miss, std::abs(terms[0] + terms[1] - terms[2] - terms[3]));
        if (s.time > ramp)
            result.amplitude_after =
                std::max(result.amplitude_after, std::abs(s.x[0] - kX0 - m.drive_travel(s.time)));
    }
    result.balance_error = worst_miss / scale;
    return result;
}

TEST(DriveRamp, ARampOfOnePeriodLeavesNoOscillation) {
    Oscillator o{5.0076e-15, 0.051, 0.0, 100.0, 0.0};
    const double T = 2.0 * std::numbers::pi / o.omega0();
    const double a = o.V / T, w2 = o.K / o.mass;
    const double dt = T / 2000.0;
    // Two periods after a ramp of one: the particle rides on its anchor.
    const RampRun whole = run_ramp(o, T, dt, 3 * 2000);
    // A ramp of half a period leaves the largest oscillation, 2a/ω² for that a.
    const double a_half = o.V / (0.5 * T);
    const RampRun half = run_ramp(o, 0.5 * T, dt, 5 * 1000);
    EXPECT_NEAR(half.amplitude_after, 2.0 * a_half / w2, 1e-3 * 2.0 * a_half / w2);
    EXPECT_LT(whole.amplitude_after, 1e-4 * 2.0 * a / w2);
    RecordProperty("amplitude_after_one_period_ramp_m", sci(whole.amplitude_after));
}

TEST(DriveRamp, EnergyBalanceClosesThroughTheRampAndIsSecondOrder) {
    // With dissipation (ζ = 0.1, relative to the ramping drive velocity) and a ramp that does
    // not end on a step: the ledger's drive work V_d(t) F^x and spring energy ½K|x0 + D − x|²
    // balance the kinetic energy to O(dt²) (with V t in place of D(t) and V for V_d they miss
    // by the whole spring energy).
    const Oscillator o = underdamped(100.0);
    const double T = o.period();
    const double ramp = 1.2345 * T;
    const RampRun coarse = run_ramp(o, ramp, T / 400.0, 3 * 400);
    const RampRun fine = run_ramp(o, ramp, T / 800.0, 3 * 800);
    RecordProperty("balance_error_T400_T800",
                   sci(coarse.balance_error) + " " + sci(fine.balance_error));
    EXPECT_LT(fine.balance_error, 1e-5);
    EXPECT_GT(coarse.balance_error, 1e-9);  // measurable, so the ratio means something
    EXPECT_NEAR(coarse.balance_error / fine.balance_error, 4.0, 0.6);
}

}  // namespace
}  // namespace tribosph::forces
