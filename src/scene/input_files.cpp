#include "scene/input_files.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/open_beneath.hpp"
#include "scene/input_error.hpp"

namespace lambert {
namespace {

constexpr int kReadFlags = O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC;
constexpr int kFolderFlags = O_PATH | O_DIRECTORY | O_CLOEXEC;

// Why an open failed, in words a user acts on.
std::string open_failure(int err) {
    switch (err) {
        case ENOENT: case ENOTDIR: return "no such file";
        case EACCES: case EPERM: return "permission denied";
        case ENAMETOOLONG: return "the file name is too long";
        case ELOOP: return "too many levels of symbolic links";
        default: return std::strerror(err);
    }
}

std::string folder_label(const std::filesystem::path& folder) { return folder.empty() ? "." : folder.string(); }

}  // namespace

InputFiles::InputFiles(InputLimits limits) : limits_(limits) {}

const InputFile& InputFiles::open(const std::filesystem::path& path, uint64_t max_file_bytes) {
    const std::string name = path.string();
    const std::filesystem::path folder_name = path.parent_path();
    // The folder first, then the file inside it: the folder that later references resolve in
    // is the one the file was opened from.
    auto folder = std::make_shared<const UniqueFd>(::open(folder_name.empty() ? "." : folder_name.c_str(), kFolderFlags));
    if (!*folder) throw InputError(quote_input(name) + ": " + open_failure(errno));
    const std::string leaf = path.filename().empty() ? "." : path.filename().string();
    UniqueFd fd(::openat(folder->get(), leaf.c_str(), kReadFlags));
    if (!fd) throw InputError(quote_input(name) + ": " + open_failure(errno));
    return finish(std::move(fd), quote_input(name), std::move(folder), folder_name, max_file_bytes, quote_input(name));
}

const InputFile& InputFiles::open_reference(const InputFile& referrer, const std::string& reference,
                                            const std::string& what, uint64_t max_file_bytes) {
    return *open_ref(referrer, reference, what, max_file_bytes, false);
}

const InputFile* InputFiles::open_reference_if_present(const InputFile& referrer, const std::string& reference,
                                                       const std::string& what, uint64_t max_file_bytes) {
    return open_ref(referrer, reference, what, max_file_bytes, true);
}

const InputFile* InputFiles::open_ref(const InputFile& referrer, const std::string& reference, const std::string& what,
                                      uint64_t max_file_bytes, bool missing_ok) {
    const std::string context = referrer.name + ": " + what + " '" + quote_input(reference) + "'";
    if (reference.empty()) throw InputError(referrer.name + ": " + what + " is empty");
    const std::size_t slash = reference.rfind('/');
    const std::string dir_part = slash == std::string::npos ? std::string() : reference.substr(0, slash == 0 ? 1 : slash);
    const int base = referrer.folder->get();

    UniqueFd fd;
    std::shared_ptr<const UniqueFd> folder = referrer.folder;
    if (limits_.allow_outside) {
        fd = UniqueFd(::openat(base, reference.c_str(), kReadFlags));
        if (!fd && missing_ok && (errno == ENOENT || errno == ENOTDIR)) return nullptr;
        if (!fd) throw InputError(context + ": " + open_failure(errno));
        if (!dir_part.empty()) folder = folder_for(base, dir_part, false);
    } else {
        fd = open_beneath(base, reference, kReadFlags);
        if (!fd && errno == EXDEV)
            throw InputError(context + " resolves outside the folder of " + referrer.name + " (" +
                             quote_input(folder_label(referrer.folder_name)) +
                             "); lambert reads no file outside it unless --allow-outside-files is given");
        if (!fd && missing_ok && (errno == ENOENT || errno == ENOTDIR)) return nullptr;
        if (!fd) throw InputError(context + ": " + open_failure(errno));
        if (!dir_part.empty()) folder = folder_for(base, dir_part, true);
    }
    if (!folder || !*folder) throw InputError(context + ": its folder cannot be opened: " + open_failure(errno));
    const std::filesystem::path joined = std::filesystem::path(referrer.folder_name) / reference;
    return &finish(std::move(fd), quote_input(joined.string()), std::move(folder), joined.parent_path(), max_file_bytes, context);
}

std::shared_ptr<const UniqueFd> InputFiles::folder_for(int base, const std::string& dir_part, bool beneath) {
    // One descriptor per folder reached: a scene that uses "models/x.obj" a thousand times, or a
    // glTF of a thousand buffers in "bufs/", must not run out of descriptors.
    auto& slot = folders_[{base, dir_part}];
    if (!slot) {
        UniqueFd fd = beneath ? open_beneath(base, dir_part, kFolderFlags) : UniqueFd(::openat(base, dir_part.c_str(), kFolderFlags));
        if (!fd) return nullptr;  // errno says why
        slot = std::make_shared<const UniqueFd>(std::move(fd));
    }
    return slot;
}

const InputFile& InputFiles::finish(UniqueFd fd, std::string name, std::shared_ptr<const UniqueFd> folder,
                                    std::filesystem::path folder_name, uint64_t max_file_bytes, const std::string& context) {
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0) throw InputError(context + ": " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw InputError(context + ": is a folder, not a file");
    if (!S_ISREG(st.st_mode)) throw InputError(context + ": not a regular file (a device, FIFO or socket)");
    const auto size = static_cast<uint64_t>(st.st_size);
    if (size > max_file_bytes)
        throw InputError(context + ": " + std::to_string(size) + " bytes is larger than the " +
                         std::to_string(max_file_bytes) + " bytes a file of this kind may have");

    auto file = std::make_unique<InputFile>();
    file->name = std::move(name);
    file->id = {static_cast<uint64_t>(st.st_dev), static_cast<uint64_t>(st.st_ino)};
    file->folder = std::move(folder);
    file->folder_name = std::move(folder_name);
    if (const auto seen = contents_.find(file->id); seen != contents_.end()) {
        file->bytes = seen->second;  // the same file under another name: read once, counted once
    } else {
        if (size > limits_.max_bytes - std::min(bytes_read_, limits_.max_bytes))
            throw InputError(context + ": reading its " + std::to_string(size) + " bytes would take the input past its budget of " +
                             std::to_string(limits_.max_bytes) + " bytes (" + std::to_string(bytes_read_) +
                             " read already; --max-input-bytes raises it)");
        auto bytes = std::make_shared<std::string>(static_cast<std::size_t>(size), '\0');
        for (uint64_t at = 0; at < size;) {
            const ssize_t n = ::pread(fd.get(), bytes->data() + at, static_cast<std::size_t>(size - at), static_cast<off_t>(at));
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) throw InputError(context + ": read error: " + std::strerror(errno));
            if (n == 0) throw InputError(context + ": the file shrank while it was being read");
            at += static_cast<uint64_t>(n);
        }
        bytes_read_ += size;
        contents_.emplace(file->id, bytes);
        file->bytes = std::move(bytes);
    }
    files_.push_back(std::move(file));
    return *files_.back();
}

}  // namespace lambert
