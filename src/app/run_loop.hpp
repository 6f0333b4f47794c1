#pragma once

#include <string>

#include "app/run_outputs.hpp"
#include "app/run_setup.hpp"
#include "app/signal_guard.hpp"
#include "io/progress.hpp"

namespace tribosph::app {

/// How the step loop ended.
struct LoopEnd {
    std::string state = "completed";  ///< "completed", "unstable" or "interrupted" (summary.json)
    std::string message;              ///< why it stopped early
    int signal = 0;                   ///< the signal that interrupted it
};

/// Steps the simulation from where it is to setup.steps, checking stability and writing the
/// outputs after each step; stops after the step during which a signal came (to any rank). After an
/// instability the simulation holds the failed step (its last good state is kept).
LoopEnd run_loop(RunSetup& setup, RunOutputs& outputs, const SignalGuard& signals,
                 io::Progress& progress);

}  // namespace tribosph::app
