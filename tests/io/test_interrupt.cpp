// Clean interrupts (core/interrupt.hpp): the second signal takes the registered child processes (a
// sweep's points, each leading its own process group) down with the program, so none outlives it.
// Run in a forked process, since the second signal ends the process that gets it; this test process
// is made the subreaper, so the orphaned grandchild comes back to it and its fate can be read.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/interrupt.hpp"

namespace creepdem {
namespace {

/// Waits up to `seconds` for `pid` (a child of this process) to end; its wait status, or -1.
int wait_for(pid_t pid, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (std::chrono::steady_clock::now() < end) {
        const pid_t r = waitpid(pid, &status, WNOHANG);
        if (r == pid) return status;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return -1;
}

TEST(Interrupt, TheSecondSignalKillsTheRegisteredChildrenAndExits) {
    ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
    int pipe_fd[2];
    ASSERT_EQ(pipe(pipe_fd), 0);
    const pid_t program = fork();
    ASSERT_GE(program, 0);
    if (program == 0) {  // the "sweep": a child in its own group, registered, then two SIGINTs
        install_interrupt_handlers();
        const pid_t point = fork();
        if (point == 0) {
            setpgid(0, 0);
            for (;;) pause();  // a point that would never stop by itself
        }
        setpgid(point, point);
        register_child_process(point);
        (void)!write(pipe_fd[1], &point, sizeof point);
        raise(SIGINT);  // the first asks for a stop: the program goes on
        if (!interrupt_requested()) _exit(3);
        raise(SIGINT);  // the second: the point's group is killed, the program exits 128 + SIGINT
        _exit(4);       // not reached
    }
    pid_t point = 0;
    ASSERT_EQ(read(pipe_fd[0], &point, sizeof point), static_cast<ssize_t>(sizeof point));
    const int program_status = wait_for(program, 10.0);
    ASSERT_TRUE(program_status != -1 && WIFEXITED(program_status)) << "the program did not exit";
    EXPECT_EQ(WEXITSTATUS(program_status), 128 + SIGINT);
    // The point was reparented to this process (the subreaper): it must have been killed, not left running.
    const int point_status = wait_for(point, 10.0);
    if (point_status == -1) kill(point, SIGKILL);  // do not leave it behind either way
    ASSERT_NE(point_status, -1) << "the point outlived the program";
    EXPECT_TRUE(WIFSIGNALED(point_status));
    EXPECT_EQ(WTERMSIG(point_status), SIGKILL);
    prctl(PR_SET_CHILD_SUBREAPER, 0);
}

}  // namespace
}  // namespace creepdem
