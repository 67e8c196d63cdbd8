// A second thread for work that is only split across cores for speed: where the system refuses
// a thread (std::system_error from pthread_create, e.g. EAGAIN under a process or memory limit),
// the caller gets no thread and does the work on its own thread instead, with the same result.
// Work that needs a thread of its own to be correct (the capture's encoder, the watchdog) does not
// use this.
#pragma once

#include <system_error>
#include <thread>

namespace lambert {

// A joinable jthread running `work()`, or a default-constructed (not joinable) one when no
// thread can be started; `work` is copied or moved only into a thread that starts, so on refusal
// the caller's lvalue is still there to be called.
template <class F>
std::jthread thread_if_possible(F& work) {
    try {
        return std::jthread([&work] { work(); });
    } catch (const std::system_error&) {
        return {};
    }
}

}  // namespace lambert
