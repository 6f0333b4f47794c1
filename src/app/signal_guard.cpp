#include "app/signal_guard.hpp"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace tribosph::app {
namespace {

volatile std::sig_atomic_t g_received = 0;
struct sigaction g_previous_int, g_previous_term;

extern "C" void on_signal(int signal) {
    if (g_received != 0) {
        static const char message[] = "tribosph: second signal, stopping at once\n";
        [[maybe_unused]] const auto written = ::write(STDERR_FILENO, message, sizeof message - 1);
        ::_exit(128 + signal);
    }
    g_received = signal;
}

}  // namespace

SignalGuard::SignalGuard() {
    g_received = 0;
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    sigaddset(&action.sa_mask, SIGINT);   // the handlers never interrupt each other, so of two
    sigaddset(&action.sa_mask, SIGTERM);  // signals exactly one is the first
    action.sa_flags = SA_RESTART;         // file writes in progress are not cut short
    sigaction(SIGINT, &action, &g_previous_int);
    sigaction(SIGTERM, &action, &g_previous_term);
}

SignalGuard::~SignalGuard() {
    sigaction(SIGINT, &g_previous_int, nullptr);
    sigaction(SIGTERM, &g_previous_term, nullptr);
}

int SignalGuard::received() const {
    return g_received;
}

}  // namespace tribosph::app
