#pragma once
// Error types and exit codes shared by the library and the CLI.
//
// InputError: the user gave something we cannot use (a scenario key, a flag, a CSV line). The message
// names the place (file:line, key or flag) and what was expected. Exit code 2.
// SimulationError: the run itself failed (NaN, blow-up, a servo that cannot hold). The message says
// why and what to change. Exit code 1.
// Internal invariants use CREEPDEM_ASSERT (programming errors, not user errors).

#include <stdexcept>
#include <string>

namespace creepdem {

inline constexpr int kExitOk = 0;
inline constexpr int kExitSimulationFailure = 1;
inline constexpr int kExitInputError = 2;

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class SimulationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The state went non-finite (a blow-up). Who catches it knows what was integrating (the explicit
/// loop, an equilibrium solve, a physical-time stage) and says what to change; `particle` is the grain's
/// id (-1: none).
class BlowUpError : public SimulationError {
public:
    BlowUpError(const std::string& what, long long particle) : SimulationError(what), particle_(particle) {}
    [[nodiscard]] long long particle() const { return particle_; }

private:
    long long particle_;
};

[[noreturn]] void assertion_failed(const char* expr, const char* file, int line);

}  // namespace creepdem

#define CREEPDEM_ASSERT(expr) ((expr) ? (void)0 : ::creepdem::assertion_failed(#expr, __FILE__, __LINE__))
