// Opening a path named inside an untrusted file so that it cannot leave a folder.
#pragma once

#include <string>

#include "io/unique_fd.hpp"

namespace lambert {

enum class BeneathMethod {
    automatic,  // openat2(RESOLVE_BENEATH) where the kernel has it, else the descriptor check
    openat2,    // openat2 only (fails with ENOSYS where the kernel lacks it)
    fd_check,   // openat, then the opened file's real path (/proc/self/fd) must lie beneath
                // the folder's real path; absolute names and names that climb out are refused first
};

// Opens `name` relative to the folder `dir_fd` with open(2) `flags` (O_CLOEXEC is added), so that
// the file reached — after "..", symbolic links and absolute names are resolved — lies beneath
// that folder. Returns the descriptor, or an invalid one with errno set: EXDEV when the name
// resolves outside the folder (or is absolute), ENOENT, EACCES, ELOOP, ... as open(2) reports.
// Symbolic links that stay beneath the folder are followed.
UniqueFd open_beneath(int dir_fd, const std::string& name, int flags,
                      BeneathMethod method = BeneathMethod::automatic);

// True when the kernel offers openat2 (Linux 5.6 and later, and not blocked by a seccomp filter).
bool have_openat2();

}  // namespace lambert
