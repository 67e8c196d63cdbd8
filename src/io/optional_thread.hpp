// A second thread for work that is only split across cores for speed: where the system refuses
// a thread (std::system_error from pthread_create, e.g. EAGAIN under a process or memory limit),
// the caller gets no thread and does the work on its own thread instead, with the same result.
// Work that needs a thread of its own to be correct (the capture's encoder, the watchdog) does not
// use this.
#pragma once

#include <exception>
#include <functional>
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

// Runs a() on this thread and b() on a second one (or b() first, on this thread, where no thread
// can be started), and returns when both are done; rethrows a()'s exception, else b()'s.
inline void run_both(const std::function<void()>& a, const std::function<void()>& b) {
    std::exception_ptr failed;
    auto second = [&] {
        try {
            b();
        } catch (...) {
            failed = std::current_exception();
        }
    };
    std::jthread helper = thread_if_possible(second);
    if (!helper.joinable()) second();
    a();  // on a throw, helper's destructor joins before the exception leaves
    if (helper.joinable()) helper.join();
    if (failed) std::rethrow_exception(failed);
}

}  // namespace lambert
