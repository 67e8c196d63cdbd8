// PNG files: written by png_encode (ISA-L igzip), read by libpng.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <functional>
#include <stdexcept>

#include "image/image.hpp"
#include "image/png_encode.hpp"

namespace lambert {

class ImageFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Thrown by write_png when its `cancel` callback asked it to stop. The temporary file is gone
// and `path` is as it was.
class WriteCancelled : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Writes an 8-bit RGB PNG (alpha dropped: lambert's frames are opaque) with fast settings
// (Up filter, igzip level 1; see png_encode.hpp). Atomic (io/atomic_file.hpp): the data goes to
// an unnamed file in the same folder that takes the name `path` only when complete, so a
// failure never leaves a partial file; a replaced file keeps its permission bits.
// `path` may be a new name or an existing regular file; any other existing file (a device such
// as /dev/full, a FIFO, a folder) is refused before anything is written, because the rename
// would replace the device node or FIFO itself.
// `cancel`, when given, is polled between rows and once more just before the rename; when it
// returns true the temporary file is removed and WriteCancelled is thrown. It must not throw.
// Throws ImageFileError naming the path and the reason.
void write_png(const std::filesystem::path& path, const ImageView8& image, const std::function<bool()>& cancel = {});

// What write_encoded runs: writes a whole file to the stream and returns "" on success,
// kEncodeCancelled when its cancel callback said stop, or the reason it failed.
using Encoder = std::function<std::string(std::FILE*)>;
inline constexpr const char* kEncodeCancelled = "cancelled";

// The write contract of write_png for any encoder: through AtomicFile, `cancel` polled once more
// before the rename, WriteCancelled or ImageFileError naming `path`.
void write_encoded(const std::filesystem::path& path, const Encoder& encoder, const std::function<bool()>& cancel = {});

// An Encoder's result from a PNG encoding: "" complete, kEncodeCancelled, or PngEncodeError's text.
std::string png_outcome(const std::function<EncodeOutcome()>& encode);

// Reads any PNG as 8-bit RGBA. Throws ImageFileError naming the path and the reason.
RgbaImage read_png(const std::filesystem::path& path);

}  // namespace lambert
