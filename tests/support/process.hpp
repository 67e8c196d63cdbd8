// Running the real `lambert` binary as a child process with what a fault test needs to see:
// its resources (peak memory), its timing, and a signal sent at a chosen moment.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace lambert::test {

struct ProcessOptions {
    std::filesystem::path cwd;           // empty: the test's working directory
    int signal = 0;                      // sent once lambert catches it (its handler is installed)
    std::chrono::milliseconds signal_delay{0};  // ... and this long after that
    std::chrono::seconds kill_after{120};       // SIGKILL then (a hang fails the test, never stalls it)
};

struct ProcessResult {
    int exit_code = -1;            // -1: ended by a signal
    int term_signal = 0;           // the signal that ended it, if any
    std::string output;            // stdout and stderr, interleaved
    long max_rss_kib = 0;          // peak resident memory of the child (getrusage ru_maxrss)
    double seconds = 0.0;          // from start to exit
    double seconds_after_signal = -1.0;  // from `signal` to exit; -1 when none was sent
    bool killed = false;           // it outlived kill_after
};

// Runs LAMBERT_BINARY with `args` (no shell).
ProcessResult run_process(const std::vector<std::string>& args, const ProcessOptions& options = {});

}  // namespace lambert::test
