#include "app/interrupt.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <ctime>
#include <string>
#include <thread>

#include <semaphore.h>
#include <signal.h>
#include <unistd.h>

#include "app/exit_codes.hpp"
#include "io/atomic_file.hpp"

namespace lambert {
namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free flag");
sem_t g_wake;                          // posted by the handler: the watchdog starts its grace period
std::atomic<double> g_deadline{0.0};   // CLOCK_MONOTONIC seconds, 0 = none
std::atomic<bool> g_installed{false};

double now_seconds() {
    timespec t{};
    ::clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void request(int sig) {
    int none = 0;
    g_signal.compare_exchange_strong(none, sig);  // keep the first request
}

extern "C" void on_signal(int sig) {
    const int saved = errno;  // the interrupted code may be about to read it
    request(sig);
    sem_post(&g_wake);  // async-signal-safe
    errno = saved;
}

const char* signal_name(int sig) {
    switch (sig) {
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        case kDeadlineSignal: return "--timeout";
        default: return "a signal";
    }
}

// Waits on the semaphore until `until` (CLOCK_REALTIME is what sem_timedwait takes; the
// monotonic deadline is converted each time). Returns true when woken by a post.
bool wait_until(double monotonic_until) {
    for (;;) {
        const double left = monotonic_until - now_seconds();
        if (left <= 0.0) return false;
        timespec abs{};
        ::clock_gettime(CLOCK_REALTIME, &abs);
        const double step = left < 3600.0 ? left : 3600.0;
        const auto whole = static_cast<time_t>(step);
        abs.tv_sec += whole;
        abs.tv_nsec += static_cast<long>((step - static_cast<double>(whole)) * 1e9);
        if (abs.tv_nsec >= 1000000000L) {
            abs.tv_sec += 1;
            abs.tv_nsec -= 1000000000L;
        }
        if (sem_timedwait(&g_wake, &abs) == 0) return true;
        if (errno != ETIMEDOUT && errno != EINTR) return false;
    }
}

[[noreturn]] void watchdog() {
    // Phase 1: wait for a signal or the deadline.
    while (g_signal.load() == 0) {
        const double deadline = g_deadline.load();
        if (deadline > 0.0) {
            if (!wait_until(deadline) && g_signal.load() == 0 && now_seconds() >= g_deadline.load())
                request(kDeadlineSignal);
        } else {
            while (sem_wait(&g_wake) != 0 && errno == EINTR) {
            }
        }
    }
    // Phase 2: the main thread has kGraceSeconds to reach a safe point and end the process.
    const double until = now_seconds() + kGraceSeconds;
    while (now_seconds() < until) wait_until(until);
    const int sig = g_signal.load();
    AtomicFile::abandon_all_for_exit();  // no temporary left, and no output appears after this
    const std::string what = sig == kDeadlineSignal ? std::string("the --timeout ran out")
                                                    : std::string("interrupted by ") + signal_name(sig);
    const std::string msg = "lambert: " + what + ": no safe point within the grace period, ended at once; no partial file left\n";
    (void)!::write(STDERR_FILENO, msg.data(), msg.size());
    ::_exit(interrupt_exit_code(sig));
}

}  // namespace

void install_interrupt_handlers() {
    if (g_installed.exchange(true)) return;
    sem_init(&g_wake, 0, 0);
    struct sigaction sa {};
    sa.sa_handler = &on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART | SA_RESETHAND;  // restart syscalls; the second signal is fatal
    for (const int sig : {SIGINT, SIGTERM}) {
        struct sigaction old {};
        // A signal ignored by the parent (e.g. `nohup`, or a shell's background job) stays ignored.
        if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        sigaction(sig, &sa, nullptr);
    }
    // The watchdog must not take the signals itself (the main thread's blocking calls would then
    // not see EINTR); it runs with them blocked.
    sigset_t block, previous;
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &block, &previous);
    std::thread(&watchdog).detach();
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
}

void set_deadline(double seconds) {
    g_deadline.store(now_seconds() + seconds);
    sem_post(&g_wake);  // the watchdog re-reads the deadline
}

bool interrupted() { return g_signal.load() != 0; }

int interrupt_signal() { return g_signal.load(); }

int interrupt_exit_code(int sig) {
    if (sig == SIGTERM) return kExitTerminated;
    if (sig == kDeadlineSignal) return kExitTimeout;
    return kExitInterrupted;
}

Interrupted::Interrupted(int sig)
    : std::runtime_error(sig == kDeadlineSignal ? std::string("the --timeout ran out")
                                                : std::string("interrupted by ") + signal_name(sig)),
      signal_(sig) {}

void throw_if_interrupted() {
    if (const int sig = g_signal.load()) throw Interrupted(sig);
}

}  // namespace lambert
