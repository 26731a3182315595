#include "core/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <unistd.h>

namespace creepdem {

namespace {

std::atomic<int> g_requests{0};
constexpr int kChildSlots = 64;
std::atomic<int> g_children[kChildSlots];  // pids of process-group leaders; 0 = free (static: zeroed)

// Async-signal-safe: an atomic increment; on the second signal, kill() of the registered children's
// groups and _exit.
extern "C" void on_stop_signal(int signal) {
    if (g_requests.fetch_add(1) >= 1) {
        for (auto& slot : g_children) {
            const int pid = slot.load();
            if (pid > 0) kill(-pid, SIGKILL);
        }
        _exit(128 + signal);
    }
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

namespace {
std::atomic<void (*)()> g_host_poll{nullptr};
}  // namespace

void set_host_interrupt_poll(void (*poll)()) { g_host_poll.store(poll); }

void poll_host_interrupt() {
    if (void (*poll)() = g_host_poll.load(std::memory_order_relaxed)) poll();
}

void register_child_process(int pid) {
    for (auto& slot : g_children) {
        int free = 0;
        if (slot.compare_exchange_strong(free, pid)) return;
    }
}

void unregister_child_process(int pid) {
    for (auto& slot : g_children) {
        int mine = pid;
        if (slot.compare_exchange_strong(mine, 0)) return;
    }
}

}  // namespace creepdem
