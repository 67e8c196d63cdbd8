// Ctrl-C (SIGINT), SIGTERM and --timeout as a request to stop, honoured promptly at any point.
//
// Contract:
//  - install_interrupt_handlers() makes SIGINT and SIGTERM record the signal (the handler is
//    async-signal-safe: an atomic store and a sem_post) and starts a watchdog thread.
//  - Long-running code polls interrupted() at safe points (after loading, after building
//    pipelines, between frames, between PNG rows and before the final rename) and unwinds with
//    throw_if_interrupted(); RAII then destroys every Vulkan object and no partial file is left.
//    main() turns Interrupted into the shell's 128 + signal: kExitInterrupted (130) for SIGINT,
//    kExitTerminated (143) for SIGTERM, and kExitTimeout (124) for the deadline.
//  - The watchdog bounds how long that may take: if the process still runs kGraceSeconds after
//    the request (inside a long frame, a large parse, a blocked open), it removes every named
//    temporary output file, blocks every later output commit (io/atomic_file.hpp) and ends the
//    process with the same exit code. Either way no partial or temporary file remains; with
//    --frames, the frames already written are whole.
//  - set_deadline(seconds) makes the request happen by itself that long after the call.
//  - A second Ctrl-C gets the default action and ends the process at once.
// Only `render` installs the handlers; other subcommands keep the default behaviour.
#pragma once

#include <stdexcept>

namespace lambert {

// How long the watchdog waits for a safe point before it ends the process itself.
inline constexpr double kGraceSeconds = 0.5;
// The pseudo signal of a passed deadline (Interrupted::signal(), interrupt_signal()).
inline constexpr int kDeadlineSignal = 0x10000;

// Idempotent; call it from the main thread before the work that should be interruptible.
void install_interrupt_handlers();

// Requests a stop `seconds` from now (> 0), as --timeout does. Needs install_interrupt_handlers().
void set_deadline(double seconds);

// True once SIGINT or SIGTERM arrived (or the deadline passed). Safe from any thread.
bool interrupted();

// The first request (SIGINT, SIGTERM or kDeadlineSignal), or 0.
int interrupt_signal();

// The exit code for a request: 130, 143 or 124.
int interrupt_exit_code(int signal);

// Thrown by throw_if_interrupted(); carries the signal number.
class Interrupted : public std::runtime_error {
public:
    explicit Interrupted(int signal);
    int signal() const { return signal_; }

private:
    int signal_;
};

// Throws Interrupted when interrupted(); otherwise does nothing.
void throw_if_interrupted();

}  // namespace lambert
