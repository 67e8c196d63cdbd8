// Whole-process measurements for `bench perf`: run a program to completion and time it, and a
// private Xvfb display for peers that need an X server (glmark2, f3d).
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

namespace lambert::bench {

struct ProcessResult {
    int exit_code = -1;     // -1: did not start or died from a signal
    double wall_ms = 0.0;   // from spawn to reap
    double max_rss_mb = 0.0;  // the child's peak resident set (VmHWM, polled every 5 ms)
    std::string output;     // stdout and stderr together
};

// Runs argv[0] (searched in PATH) with `env_extra` ("NAME=value") added to the environment,
// waits for it and returns what happened. Never throws for a program that is missing: it
// returns exit_code -1 (or 127 from the shell convention).
ProcessResult run_process(const std::vector<std::string>& argv, const std::vector<std::string>& env_extra = {});

// True when `program` is an executable in PATH.
bool have_program(const std::string& program);

// An Xvfb server started for this run on a free display and stopped (by its pid) on
// destruction. display() is empty when Xvfb is missing or failed to start.
class XvfbServer {
public:
    explicit XvfbServer(const std::string& screen = "1920x1080x24");
    ~XvfbServer();
    XvfbServer(const XvfbServer&) = delete;
    XvfbServer& operator=(const XvfbServer&) = delete;
    const std::string& display() const { return display_; }  // e.g. ":7"

private:
    pid_t pid_ = -1;
    std::string display_;
};

}  // namespace lambert::bench
