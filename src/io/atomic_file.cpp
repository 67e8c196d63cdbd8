#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <mutex>
#include <random>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace lambert {
namespace {

// Named temporaries alive in this process, for abandon_all_for_exit(). The mutex also orders
// commits against it: a commit either completes before it or never starts.
struct Registry {
    std::mutex mutex;
    std::vector<std::pair<int, std::string>> names;  // (folder fd, name)

    void add(int dir, const std::string& name) { names.emplace_back(dir, name); }
    void remove(int dir, const std::string& name) {
        for (auto it = names.begin(); it != names.end(); ++it)
            if (it->first == dir && it->second == name) {
                names.erase(it);
                return;
            }
    }
};

Registry& registry() {
    static Registry* r = new Registry;  // never destroyed: the watchdog may use it during exit
    return *r;
}

std::string random_temp_name() {
    static thread_local std::mt19937_64 rng{std::random_device{}() ^ (static_cast<uint64_t>(::getpid()) << 32)};
    static const char digits[] = "0123456789abcdef";
    std::string name = ".lambert-";
    uint64_t v = rng();
    for (int i = 0; i < 8; ++i, v >>= 4) name += digits[v & 15];
    return name + ".tmp";
}

bool proc_fd_usable() { return ::access("/proc/self/fd", X_OK) == 0; }

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
    if (target_.filename().empty()) fail("the name ends in a folder separator");
    struct stat st {};
    if (::stat(target_.c_str(), &st) == 0) {
        if (!S_ISREG(st.st_mode))
            throw OutputFileError("cannot write " + target_.string() +
                                  ": it exists and is not a regular file (a device, FIFO or folder); lambert only "
                                  "creates or replaces regular files");
        replaces_ = true;
    }
    const std::filesystem::path folder = target_.parent_path().empty() ? "." : target_.parent_path();
    dir_ = UniqueFd(::open(folder.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC));
    if (!dir_) fail(std::strerror(errno));

    if (proc_fd_usable()) {
        fd_ = UniqueFd(::openat(dir_.get(), ".", O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666));
        if (fd_) return;
        // Filesystems without unnamed files answer EOPNOTSUPP (old kernels: EISDIR or EINVAL).
        if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) fail(std::strerror(errno));
    }
    for (int attempt = 0; !fd_; ++attempt) {
        std::lock_guard<std::mutex> lock(registry().mutex);
        temp_name_ = random_temp_name();
        fd_ = UniqueFd(::openat(dir_.get(), temp_name_.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0666));
        if (fd_) {
            registry().add(dir_.get(), temp_name_);
        } else if (errno != EEXIST || attempt == 100) {
            const int err = errno;
            temp_name_.clear();
            fail(std::strerror(err));
        }
    }
}

AtomicFile::~AtomicFile() { drop(); }

void AtomicFile::fail(const std::string& reason) const {
    throw OutputFileError("cannot write " + target_.string() + ": " + reason);
}

void AtomicFile::drop() noexcept {
    if (!temp_name_.empty()) {
        std::lock_guard<std::mutex> lock(registry().mutex);
        ::unlinkat(dir_.get(), temp_name_.c_str(), 0);
        registry().remove(dir_.get(), temp_name_);
        temp_name_.clear();
    }
    fd_.reset();
}

void AtomicFile::commit() {
    if (!fd_) fail("nothing to commit");
    if (::fsync(fd_.get()) != 0 && errno != EINVAL) {
        const int err = errno;
        drop();
        fail(std::strerror(err));
    }
    struct stat old {};
    if (replaces_ && ::stat(target_.c_str(), &old) == 0 && S_ISREG(old.st_mode)) {
        // Permission bits only: set-user/group-ID bits are not carried onto a new file.
        if (::fchown(fd_.get(), old.st_uid, old.st_gid) != 0) (void)::fchown(fd_.get(), static_cast<uid_t>(-1), old.st_gid);
        ::fchmod(fd_.get(), old.st_mode & 0777);
    }
    const std::string leaf = target_.filename().string();
    std::lock_guard<std::mutex> lock(registry().mutex);
    int err = 0;
    if (temp_name_.empty()) {
        const std::string self = "/proc/self/fd/" + std::to_string(fd_.get());
        if (::linkat(AT_FDCWD, self.c_str(), dir_.get(), leaf.c_str(), AT_SYMLINK_FOLLOW) == 0) {
            fd_.reset();
            return;
        }
        err = errno;
        if (err == EEXIST) {  // the name is taken: link under a temporary name, rename over it
            err = 0;
            for (int attempt = 0;; ++attempt) {
                temp_name_ = random_temp_name();
                if (::linkat(AT_FDCWD, self.c_str(), dir_.get(), temp_name_.c_str(), AT_SYMLINK_FOLLOW) == 0) {
                    registry().add(dir_.get(), temp_name_);
                    break;
                }
                if (errno != EEXIST || attempt == 100) {
                    err = errno;
                    temp_name_.clear();
                    break;
                }
            }
        }
    }
    if (err == 0 && ::renameat(dir_.get(), temp_name_.c_str(), dir_.get(), leaf.c_str()) != 0) err = errno;
    if (!temp_name_.empty()) {
        if (err != 0) ::unlinkat(dir_.get(), temp_name_.c_str(), 0);
        registry().remove(dir_.get(), temp_name_);
        temp_name_.clear();
    }
    fd_.reset();
    if (err != 0) fail(std::strerror(err));
}

void AtomicFile::abandon_all_for_exit() {
    registry().mutex.lock();  // held until the process ends: no commit can start after this
    for (const auto& [dir, name] : registry().names) ::unlinkat(dir, name.c_str(), 0);
    registry().names.clear();
}

}  // namespace lambert
