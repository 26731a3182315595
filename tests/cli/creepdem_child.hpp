#pragma once
// The creepdem binary as a child process, for tests that signal it or time it: arguments, working
// folder, stderr captured, an optional signal after a delay, and the exit code (128 + signal when it
// died of one).

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace creepdem::test {

inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct ChildExit {
    int code = -1;        ///< exit status, or 128 + signal
    std::string err;      ///< its stderr
    double seconds = 0.0; ///< wall clock
};

/// Runs `program args` in `dir` (the creepdem binary unless `program` is given); sends `signal` after
/// `delay_s` when it is not 0, or, when `ready` is given, as soon as ready() says so.
inline ChildExit run_child(const std::vector<std::string>& args, const std::filesystem::path& dir, int signal = 0,
                           double delay_s = 0.0, const std::string& program = CREEPDEM_BINARY,
                           const std::function<bool()>& ready = {}) {
    const std::filesystem::path err = dir / "stderr.txt";
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        if (chdir(dir.c_str()) != 0) _exit(99);
        const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(fd, 2);
        const int null = open("/dev/null", O_WRONLY);
        dup2(null, 1);
        std::vector<char*> argv{const_cast<char*>(program.c_str())};
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execvp(program.c_str(), argv.data());
        _exit(98);
    }
    int status = 0;
    bool exited = false;
    if (signal && ready) {
        while (!(exited = waitpid(pid, &status, WNOHANG) == pid) && !ready()) usleep(50000);
        if (!exited) kill(pid, signal);
    } else if (signal) {
        usleep(static_cast<useconds_t>(delay_s * 1e6));
        kill(pid, signal);
    }
    if (!exited) waitpid(pid, &status, 0);
    ChildExit e;
    e.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    e.err = slurp(err);
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return e;
}

}  // namespace creepdem::test
