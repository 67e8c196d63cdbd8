#include "app/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <string>

#include <signal.h>

namespace lambert {
namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free flag");

extern "C" void on_signal(int sig) {
    int none = 0;
    g_signal.compare_exchange_strong(none, sig);  // keep the first signal
}

const char* signal_name(int sig) {
    switch (sig) {
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        default: return "a signal";
    }
}

}  // namespace

void install_interrupt_handlers() {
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
}

bool interrupted() { return g_signal.load() != 0; }

int interrupt_signal() { return g_signal.load(); }

Interrupted::Interrupted(int sig)
    : std::runtime_error(std::string("interrupted by ") + signal_name(sig)), signal_(sig) {}

void throw_if_interrupted() {
    if (const int sig = g_signal.load()) throw Interrupted(sig);
}

}  // namespace lambert
