// The files one input (a scene file or a model, with everything it names) is read from, under
// lambert's trust model for untrusted files (docs/reliability.md):
//  - The file the user names is opened as named. Every file named *inside* a file — a glTF
//    buffer, an OBJ's mtllib, a scene file's mesh — resolves beneath the folder of the file that
//    names it, after "..", symbolic links and absolute names are resolved (openat2 with
//    RESOLVE_BENEATH, or the same check made on the opened descriptor), unless the limits allow
//    outside files. Nothing is looked up in the working directory.
//  - Each file is opened once (O_NONBLOCK: a FIFO cannot block the open), checked on the
//    descriptor (a regular file, within its size limit and the input's byte budget) and read
//    through that descriptor, so a file swapped between a check and a read is never read.
//  - A file reached under several names (same device and inode) is read once; the distinct
//    files of one input together read at most InputLimits::max_bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "io/unique_fd.hpp"

namespace lambert {

struct InputLimits {
    static constexpr uint64_t kDefaultMaxBytes = uint64_t{1} << 30;  // 1 GiB
    uint64_t max_bytes = kDefaultMaxBytes;  // all distinct files of one input together
    bool allow_outside = false;             // --allow-outside-files: references may go anywhere
};

// One opened file. `name` is how messages call it: the path as the user gave it, or the
// referring file's folder joined with the reference.
struct InputFile {
    std::string name;
    std::shared_ptr<const std::string> bytes;
    std::pair<uint64_t, uint64_t> id;  // (device, inode): the same file under any name
    std::shared_ptr<const UniqueFd> folder;  // where its own references resolve
    std::filesystem::path folder_name;       // that folder as messages call it
};

class InputFiles {
public:
    explicit InputFiles(InputLimits limits = {});

    // The file the user named (command line). Throws InputError("<path>: <reason>") when it is
    // missing, not a regular file, larger than max_file_bytes or over the budget.
    const InputFile& open(const std::filesystem::path& path, uint64_t max_file_bytes);

    // `reference`, as written inside `referrer` for the purpose `what` (e.g. "buffer 0 uri"),
    // resolved beneath referrer's folder. Throws InputError naming the referrer, `what` and the
    // (quoted) reference: "... resolves outside the folder of <referrer>" for a refusal, or the
    // reason it cannot be read. The contents of a refused file are never read.
    const InputFile& open_reference(const InputFile& referrer, const std::string& reference, const std::string& what,
                                    uint64_t max_file_bytes);

    // The same, but nullptr when the reference names no file (ENOENT): for references whose
    // absence is not an error (an OBJ's mtllib). Every other failure throws as above.
    const InputFile* open_reference_if_present(const InputFile& referrer, const std::string& reference,
                                               const std::string& what, uint64_t max_file_bytes);

    const InputLimits& limits() const { return limits_; }
    uint64_t bytes_read() const { return bytes_read_; }

private:
    const InputFile* open_ref(const InputFile& referrer, const std::string& reference, const std::string& what,
                              uint64_t max_file_bytes, bool missing_ok);
    std::shared_ptr<const UniqueFd> folder_for(int base, const std::string& dir_part, bool beneath);
    const InputFile& finish(UniqueFd fd, std::string name, std::shared_ptr<const UniqueFd> folder,
                            std::filesystem::path folder_name, uint64_t max_file_bytes, const std::string& context);

    InputLimits limits_;
    uint64_t bytes_read_ = 0;
    std::map<std::pair<uint64_t, uint64_t>, std::shared_ptr<const std::string>> contents_;
    std::vector<std::unique_ptr<InputFile>> files_;  // stable addresses for the references handed out
    std::map<std::pair<int, std::string>, std::shared_ptr<const UniqueFd>> folders_;  // (base fd, path) -> folder
};

}  // namespace lambert
