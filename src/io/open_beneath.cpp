#include "io/open_beneath.hpp"

#include <cerrno>
#include <climits>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <linux/openat2.h>  // struct open_how, RESOLVE_BENEATH
#include <sys/syscall.h>
#include <unistd.h>

namespace lambert {
namespace {

int sys_openat2(int dir_fd, const char* name, int flags) {
    open_how how{};
    how.flags = static_cast<unsigned long long>(flags);
    how.resolve = RESOLVE_BENEATH;
    return static_cast<int>(::syscall(SYS_openat2, dir_fd, name, &how, sizeof how));
}

// The real path behind a descriptor, from /proc/self/fd; empty when it cannot be read.
std::string real_path(int fd) {
    const std::string link = "/proc/self/fd/" + std::to_string(fd);
    char buf[PATH_MAX];
    const ssize_t n = ::readlink(link.c_str(), buf, sizeof buf);
    if (n <= 0 || static_cast<std::size_t>(n) >= sizeof buf) return {};
    return std::string(buf, static_cast<std::size_t>(n));
}

// False for an absolute name or one whose ".." components climb above its start.
bool stays_below_lexically(const std::string& name) {
    if (!name.empty() && name[0] == '/') return false;
    long depth = 0;
    for (std::size_t at = 0; at <= name.size();) {
        const std::size_t end = std::min(name.find('/', at), name.size());
        const std::string_view part(name.data() + at, end - at);
        if (part == "..") {
            if (--depth < 0) return false;
        } else if (!part.empty() && part != ".") {
            ++depth;
        }
        at = end + 1;
    }
    return true;
}

UniqueFd open_checked(int dir_fd, const std::string& name, int flags) {
    if (!stays_below_lexically(name)) {
        errno = EXDEV;
        return {};
    }
    UniqueFd fd(::openat(dir_fd, name.c_str(), flags));
    if (!fd) return {};
    const std::string dir = real_path(dir_fd), file = real_path(fd.get());
    // Fail closed: without /proc the check cannot be made, and the file is not used. The folder
    // itself ("." or "sub/..") counts as beneath.
    const bool beneath = !dir.empty() && !file.empty() &&
                         (file == dir || dir == "/" ||
                          (file.size() > dir.size() + 1 && file.compare(0, dir.size(), dir) == 0 && file[dir.size()] == '/'));
    if (!beneath) {
        errno = EXDEV;
        return {};
    }
    return fd;
}

}  // namespace

bool have_openat2() {
    static const bool available = [] {
        const int fd = sys_openat2(AT_FDCWD, ".", O_PATH | O_DIRECTORY | O_CLOEXEC);  // relative: "/" is refused
        if (fd >= 0) ::close(fd);
        return fd >= 0;
    }();
    return available;
}

UniqueFd open_beneath(int dir_fd, const std::string& name, int flags, BeneathMethod method) {
    flags |= O_CLOEXEC;
    if (name.empty()) {
        errno = ENOENT;
        return {};
    }
    if (method == BeneathMethod::fd_check || (method == BeneathMethod::automatic && !have_openat2()))
        return open_checked(dir_fd, name, flags);
    for (int attempt = 0;; ++attempt) {
        const int fd = sys_openat2(dir_fd, name.c_str(), flags);
        if (fd >= 0) return UniqueFd(fd);
        // EAGAIN: a rename raced the lookup (the kernel asks to retry); EINTR: a signal. Both
        // bounded, so a hostile folder that keeps renaming cannot hold the loader forever.
        if ((errno != EAGAIN && errno != EINTR) || attempt == 64) return {};
    }
}

}  // namespace lambert
