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
/// first as energy from nowhere, or as internal energy drawn below its start. Checked from step
/// sqrt(10 / bound) on (100 steps at the default 1e-3): over the first n steps of a power that
/// rises from zero (a start, a ramp) the trapezoidal works themselves are off by up to ~1/n² of
/// the budget (measured: 0.5, 0.04, 0.01, 8e-5 after 1, 5, 10, 50 steps).
std::optional<std::string> energy_problem(const analysis::EnergyLedger& ledger,
                                          const integrate::RunParams& run, long step) {
    const double bound = run.max_energy_error;
    if (static_cast<double>(step) < std::sqrt(10.0 / bound)) return std::nullopt;
    const std::string remedy = run.integrator == "kdk"
                                   ? "use a smaller run.courant, or run.integrator = \"staggered\""
                                   : "use a smaller run.courant";
    const analysis::EnergyBalance balance = ledger.balance();
    const double error = balance.error();
    if (error > bound)
        return fmt::format(
            "the energy balance error is {:.3g} (bound run.max_energy_error = {:.3g}): the scheme "
            "creates energy; {}",
            error, bound, remedy);
    if (ledger.internal_change() < -bound * balance.scale)
        return fmt::format(
            "the internal energy fell by {:.3g} J, {:.3g} of the energy budget's largest term "
            "(bound run.max_energy_error = {:.3g}); {}",
            -ledger.internal_change(), -ledger.internal_change() / balance.scale, bound, remedy);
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
