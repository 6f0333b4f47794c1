#include "app/run_loop.hpp"

#include <fmt/format.h>

#include <csignal>

namespace tribosph::app {

LoopEnd run_loop(RunSetup& setup, RunOutputs& outputs, const SignalGuard& signals,
                 io::Progress& progress) {
    auto& sim = *setup.sim;
    for (long n = sim.steps_done() + 1; n <= setup.steps; ++n) {
        sim.step();
        if (auto problem = sim.check_stability())
            return {"unstable", fmt::format("numerical instability at step {} (t = {:.6g} ns): {}",
                                            n, sim.state().time * 1e9, *problem)};
        const analysis::Observables o = sim.observe();
        setup.ledger.advance(o, sim.dt());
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
