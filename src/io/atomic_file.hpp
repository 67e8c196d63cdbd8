// A new file that appears whole under its name or not at all.
//
// Contract:
//  - The data goes to an unnamed file (O_TMPFILE) in the target's folder where the filesystem
//    offers one, so no temporary name ever exists and even SIGKILL leaves nothing behind. Where
//    it does not, to a hidden temporary ".lambert-XXXXXXXX.tmp" (short, so any target name up to
//    NAME_MAX works), removed on every path out but SIGKILL.
//  - commit() syncs the data and gives it the target's name: linked in directly when the name is
//    free; otherwise linked under a temporary name and renamed over the target (rename is
//    atomic: a reader sees the old file or the new one). A replaced regular file's permission
//    bits (and, where allowed, owner) carry over to the new one; a new file gets 0666 & ~umask.
//  - An existing target that is not a regular file (a device such as /dev/full, a FIFO, a
//    folder) is refused before anything is written: a rename would replace the node itself.
//  - Destroyed without commit(): nothing is left.
//  - abandon_all_for_exit() is for a process about to _exit() from another thread (the
//    interrupt watchdog): it removes every named temporary and blocks all later commits, so no
//    file appears after it returns.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/unique_fd.hpp"

namespace lambert {

class OutputFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class AtomicFile {
public:
    // Throws OutputFileError("cannot write <target>: <reason>").
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    int fd() const { return fd_.get(); }
    bool unnamed() const { return temp_name_.empty(); }  // O_TMPFILE in use
    // Throws OutputFileError; afterwards (even on a throw) the object holds nothing.
    void commit();

    static void abandon_all_for_exit();

private:
    [[noreturn]] void fail(const std::string& reason) const;
    void drop() noexcept;

    std::filesystem::path target_;
    UniqueFd dir_;
    UniqueFd fd_;
    std::string temp_name_;  // empty with O_TMPFILE
    bool replaces_ = false;  // the target existed when this object was made
};

}  // namespace lambert
