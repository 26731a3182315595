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

/// An input error found after parsing (a genesis box too small for a grain count, a specimen file that
/// is missing, a problem that is not quasi-static), raised by code that does not know the scenario file:
/// `key` is the dotted scenario key responsible ("specimen.genesis.width"). The run catches it and
/// locates it (locate_key_error, scenario/scenario.hpp): "file:line:col: [table] key: message".
class KeyedInputError : public InputError {
public:
    KeyedInputError(std::string key, const std::string& message) : InputError(message), key_(std::move(key)) {}
    [[nodiscard]] const std::string& key() const { return key_; }

private:
    std::string key_;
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
