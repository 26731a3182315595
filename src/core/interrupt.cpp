#include "core/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <unistd.h>

namespace creepdem {

namespace {

std::atomic<int> g_requests{0};

// Async-signal-safe: an atomic increment, and _exit on the second signal.
extern "C" void on_stop_signal(int signal) {
    if (g_requests.fetch_add(1) >= 1) _exit(128 + signal);
}

}  // namespace

void install_interrupt_handlers() {
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

bool interrupt_requested() { return g_requests.load(std::memory_order_relaxed) > 0; }

}  // namespace creepdem
