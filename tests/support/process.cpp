#include "support/process.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <thread>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace lambert::test {
namespace {

// True once the process has a handler installed for `sig` (SigCgt in /proc/PID/status).
bool catches(pid_t pid, int sig) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1;
    return false;
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& args, const ProcessOptions& options) {
    ProcessResult r;
    char log_name[] = "/tmp/lambert-process-XXXXXX";
    const int log = ::mkstemp(log_name);
    if (log < 0) return r;
    ::unlink(log_name);
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::dup2(log, 1);
        ::dup2(log, 2);
        ::signal(SIGINT, SIG_DFL);  // a test runner in the background may have them ignored
        ::signal(SIGTERM, SIG_DFL);
        if (!options.cwd.empty() && ::chdir(options.cwd.c_str()) != 0) ::_exit(126);
        std::vector<char*> argv{const_cast<char*>(LAMBERT_BINARY)};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(LAMBERT_BINARY, argv.data());
        ::_exit(127);
    }
    if (pid < 0) {
        ::close(log);
        return r;
    }
    const auto kill_at = start + options.kill_after;
    int status = 0;
    rusage usage{};
    bool done = false;
    auto poll = [&] {
        if (!done && ::wait4(pid, &status, WNOHANG, &usage) == pid) done = true;
        return done;
    };
    clock::time_point signalled{};
    if (options.signal != 0) {
        while (!poll() && !catches(pid, options.signal) && clock::now() < kill_at)
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        const auto at = clock::now() + options.signal_delay;
        while (!poll() && clock::now() < at) std::this_thread::sleep_for(std::chrono::microseconds(200));
        if (!done) {
            signalled = clock::now();
            ::kill(pid, options.signal);
        }
    }
    while (!poll()) {
        if (clock::now() >= kill_at) {
            ::kill(pid, SIGKILL);
            r.killed = true;
            ::wait4(pid, &status, 0, &usage);
            done = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    const auto end = clock::now();
    r.seconds = std::chrono::duration<double>(end - start).count();
    if (signalled != clock::time_point{}) r.seconds_after_signal = std::chrono::duration<double>(end - signalled).count();
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.term_signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    r.max_rss_kib = usage.ru_maxrss;
    ::lseek(log, 0, SEEK_SET);
    char buf[4096];
    for (ssize_t n; (n = ::read(log, buf, sizeof buf)) > 0;) r.output.append(buf, static_cast<std::size_t>(n));
    ::close(log);
    return r;
}

}  // namespace lambert::test
