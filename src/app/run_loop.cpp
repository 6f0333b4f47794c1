#include "app/run_loop.hpp"

#include <fmt/format.h>

#include <cmath>
#include <csignal>
#include <optional>
#include <string>

namespace tribosph::app {

namespace {

/// Empty while the energy budget closes; otherwise what went wrong: a scheme that amplifies its
/// waves slowly (no bound on speed, displacement or density fires for thousands of steps) shows
/// first as energy from nowhere, or as internal energy drawn below its start.
///
/// The first check is at step n0 = sqrt(10 / bound) (100 steps at the default 1e-3), and what is
/// checked is the residual's drift since n0 over the largest budget term seen so far: over the
/// first n steps of a power that rises from zero (a start, a ramp) the trapezoidal works are off
/// by up to ~1/n² of the budget (measured: 0.5, 0.04, 0.01, 8e-5 after 1, 5, 10, 50 steps), an
/// offset that stays; and where energy swings between the slider's motion and stiff interface
/// springs the budget's largest term passes through zero while the residual does not. Measured
/// as the whole residual over the present largest term, both stopped sound runs (the stick-slip
/// map's stiff interfaces: 1.05e-3 to 3.0e-3 at steps 100-185); their drift stays below 5.4e-4
/// (scripts/energy_guard_margin.py), while a growing scheme's drift passes any bound.
std::optional<std::string> energy_problem(analysis::EnergyLedger& ledger,
                                          const integrate::RunParams& run, long step) {
    const double bound = run.max_energy_error;
    const auto first_check = static_cast<long>(std::ceil(std::sqrt(10.0 / bound)));
    if (step < first_check) return std::nullopt;
    ledger.mark_reference();  // at the first check (kept from a checkpoint after it)
    const std::string remedy = run.integrator == "kdk"
                                   ? "use a smaller run.courant, or run.integrator = \"staggered\""
                                   : "use a smaller run.courant";
    const analysis::EnergyBalance drift = ledger.drift_since_reference();
    const double error = drift.error();
    if (!(error <= bound))  // NaN too
        return fmt::format(
            "the energy balance error since step {} is {:.3g} (bound run.max_energy_error = "
            "{:.3g}): the scheme {} energy; {}",
            first_check, error, bound, drift.residual < 0 ? "loses" : "creates", remedy);
    if (ledger.internal_change() < -bound * drift.scale)
        return fmt::format(
            "the internal energy fell by {:.3g} J, {:.3g} of the energy budget's largest term "
            "(bound run.max_energy_error = {:.3g}); {}",
            -ledger.internal_change(), -ledger.internal_change() / drift.scale, bound, remedy);
    return std::nullopt;
}

}  // namespace

LoopEnd run_loop(RunSetup& setup, RunOutputs& outputs, const SignalGuard& signals,
                 io::Progress& progress) {
    auto& sim = *setup.sim;
    for (long n = sim.steps_done() + 1; n <= setup.steps; ++n) {
        sim.step();
        if (auto problem = sim.check_stability())
            return {"unstable", fmt::format("numerical instability at step {} (t = {:.6g} ns): {}",
                                            n, sim.state().time * 1e9, *problem)};
        const analysis::Observables o = sim.observe();
        const auto ledger_before = setup.ledger.save();
        setup.ledger.advance(o, sim.dt());
        if (auto problem = energy_problem(setup.ledger, setup.config.run, n)) {
            setup.ledger.restore(ledger_before);  // the budget of the last good step
            return {"unstable", fmt::format("numerical instability at step {} (t = {:.6g} ns): {}",
                                            n, sim.state().time * 1e9, *problem)};
        }
        outputs.after_step(n, o);
        progress.update(n, sim.state().time, o.cof);
        // A signal may reach the ranks at different steps: they stop together.
        if (const int sig = sim.comm().max(signals.received()))
            return {"interrupted",
                    fmt::format(
                        "interrupted by {} after step {}; continue with: tribosph run --restart {}",
                        sig == SIGINT ? "SIGINT" : "SIGTERM", n, setup.dir.string()),
                    sig};
    }
    return {};
}

}  // namespace tribosph::app
