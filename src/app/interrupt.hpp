// Ctrl-C (SIGINT) and SIGTERM as a request to stop at the next safe point, instead of dying in
// the middle of writing a file.
//
// Contract:
//  - install_interrupt_handlers() makes SIGINT and SIGTERM only record the signal (the handler is
//    async-signal-safe and does nothing else). Interrupted system calls are restarted.
//  - Long-running code polls interrupted() at safe points (after loading, after building
//    pipelines, between frames, between PNG rows and before the final rename) and unwinds with
//    throw_if_interrupted(); RAII then destroys every Vulkan object and write_png removes its
//    temporary file, so an interrupted run leaves no partial output.
//  - main() turns Interrupted into the shell's 128 + signal: kExitInterrupted (130) for SIGINT,
//    kExitTerminated (143) for SIGTERM (app/exit_codes.hpp).
//  - Each handler fires once: a second Ctrl-C gets the default action and ends the process at
//    once (the way out when a safe point is far away; a hidden temporary file may then remain).
// Only `render` installs the handlers; other subcommands keep the default behaviour.
#pragma once

#include <stdexcept>

namespace lambert {

// Idempotent; call it from the main thread before the work that should be interruptible.
void install_interrupt_handlers();

// True once SIGINT or SIGTERM arrived after install_interrupt_handlers(). Safe from any thread.
bool interrupted();

// The first signal that arrived (SIGINT or SIGTERM), or 0.
int interrupt_signal();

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
