#pragma once
// Clean interrupts (docs/checkpoints.md): SIGINT and SIGTERM ask a run to stop at its next step
// boundary, where it writes a checkpoint and its outputs so far; a second signal exits at once
// (every output file is written atomically, so only complete files are left).

#include <string>

namespace creepdem {

/// Exit code of a run stopped by a signal, after it saved its state: 128 + SIGINT (the shell's).
inline constexpr int kExitInterrupted = 130;

/// Installs the handlers of SIGINT and SIGTERM (the command-line program does, once).
void install_interrupt_handlers();
/// Whether a stop was asked for (by a signal).
[[nodiscard]] bool interrupt_requested();

/// A host program's own look for a stop (the Python module: Ctrl-C, raised as KeyboardInterrupt), for
/// long set-up work that has no step boundary of a test to stop at (a genesis). It may throw. Set once.
void set_host_interrupt_poll(void (*poll)());
/// Calls the host's poll, if one is set (genesis, every 50 of its cycles).
void poll_host_interrupt();

/// A child process leading its own process group (a sweep's point) that the second signal must stop
/// too: the handler then kills its group (SIGKILL) before it exits, so no child outlives the program
/// (files are written atomically, so the child leaves only complete ones). Up to 64 at a time; more are
/// not tracked. Async-signal-safe bookkeeping (atomic slots).
void register_child_process(int pid);
void unregister_child_process(int pid);

/// Thrown at the step boundary where a run stopped on request, after its checkpoint and outputs.
struct Interrupted {
    unsigned long long step = 0;  ///< the world's step count there
    /// What was kept, when it is not "the state is saved" (a genesis stopped keeps nothing).
    std::string message;
};

}  // namespace creepdem
